#pragma once
/// User errors in configuration, command lines and files. Caught in main(),
/// printed, and turned into a non-zero exit code.

#include <stdexcept>
#include <string>
#include <vector>

namespace mact::common {

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

/// Throws ConfigError "<context>.<field> = <value>: must be <what>" unless ok.
void require(bool ok, const std::string& context, const std::string& field, double value,
             const std::string& what);
/// value must be finite and > 0.
void require_positive(const std::string& context, const std::string& field, double value);
/// value must be finite and >= 0.
void require_non_negative(const std::string& context, const std::string& field, double value);
/// A CPU list: each CPU in [0, 1023], each once (sched_setaffinity sets).
void require_cpu_list(const std::string& context, const std::string& field, const std::vector<int>& cpus);
/// value must be finite and in [lo, hi].
void require_in_range(const std::string& context, const std::string& field, double value,
                      double lo, double hi);

}  // namespace mact::common
