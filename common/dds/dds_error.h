#pragma once
/// Failures of the DDS middleware at run time (an entity that could not be
/// created, a type that could not be registered). Profile files and names are
/// user input: those throw mact::common::ConfigError instead.

#include <stdexcept>
#include <string>

namespace mact::common::dds {

class DdsError : public std::runtime_error {
 public:
  explicit DdsError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace mact::common::dds
