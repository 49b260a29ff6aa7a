#include "common/dds/topics.h"

#include <algorithm>

#include "common/util/config_error.h"

namespace mact::common::dds {
namespace {

bool printable_without_space(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u > 0x20 && u != 0x7f;
  });
}

}  // namespace

std::string topic_name(std::string_view prefix, std::string_view name) {
  if (!printable_without_space(prefix)) {
    throw ConfigError("DDS topic prefix '" + std::string(prefix) +
                      "': must not contain whitespace or control characters");
  }
  if (name.empty() || !printable_without_space(name)) {
    throw ConfigError("DDS topic name '" + std::string(name) +
                      "': must be non-empty, without whitespace or control characters");
  }
  std::string result;
  result.reserve(prefix.size() + name.size());
  result.append(prefix);
  result.append(name);
  return result;
}

std::string topic_name(std::string_view name) { return topic_name(kDefaultTopicPrefix, name); }

}  // namespace mact::common::dds
