#include "common/dds/topics.h"

#include <algorithm>
#include <cctype>
#include <vector>

#include "common/util/config_error.h"

namespace mact::common::dds {
namespace {

bool printable_without_space(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u > 0x20 && u != 0x7f;
  });
}

bool identifier_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// Splits on every occurrence of `separator`; empty pieces are kept.
std::vector<std::string_view> split(std::string_view text, std::string_view separator) {
  std::vector<std::string_view> pieces;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    if (at == std::string_view::npos) {
      pieces.push_back(text.substr(start));
      return pieces;
    }
    pieces.push_back(text.substr(start, at - start));
    start = at + separator.size();
  }
}

// ROS 2 topic name rules (rcl's validation, without '~' and '{}' substitutions).
bool valid_ros2_topic_name(std::string_view name) {
  for (const std::string_view token : split(name, "/")) {
    if (token.empty() || std::isdigit(static_cast<unsigned char>(token.front())) != 0 ||
        !std::all_of(token.begin(), token.end(), identifier_char)) {
      return false;
    }
  }
  return true;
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

std::string ros2_topic_name(std::string_view prefix, std::string_view name) {
  const std::string ros_name = topic_name(prefix, name);
  if (!valid_ros2_topic_name(ros_name)) {
    throw ConfigError("ROS 2 topic name '" + ros_name +
                      "': must be tokens of letters, digits and '_' separated by single '/', "
                      "none starting with a digit, without a trailing '/'");
  }
  return std::string(kRos2TopicPrefix) + ros_name;
}

std::string ros2_topic_name(std::string_view name) {
  return ros2_topic_name(kDefaultTopicPrefix, name);
}

std::string ros2_type_name(std::string_view dds_type_name) {
  const std::vector<std::string_view> scopes = split(dds_type_name, "::");
  const bool well_formed =
      scopes.size() >= 2 && std::all_of(scopes.begin(), scopes.end(), [](std::string_view scope) {
        return !scope.empty() && std::all_of(scope.begin(), scope.end(), identifier_char);
      });
  if (!well_formed) {
    throw ConfigError("DDS type name '" + std::string(dds_type_name) +
                      "': must be <scope>::...::<Type> with non-empty scopes of letters, "
                      "digits and '_'");
  }
  const std::string_view type = scopes.back();
  if (scopes.size() >= 3 && scopes[scopes.size() - 2] == "dds_" && type.size() > 1 &&
      type.back() == '_') {
    return std::string(dds_type_name);
  }
  std::string result(dds_type_name.substr(0, dds_type_name.size() - type.size()));
  result.append("dds_::");
  result.append(type);
  result.push_back('_');
  return result;
}

}  // namespace mact::common::dds
