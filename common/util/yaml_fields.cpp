#include "common/util/yaml_fields.h"

#include <fstream>
#include <sstream>

namespace mact::common {

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ConfigError(path + ": cannot open file");
  try {
    return YAML::Load(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": YAML parse error: " + e.what());
  }
}

FieldReader::FieldReader(const YAML::Node& node, std::string context)
    : node_(node), context_(std::move(context)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(context_ + ": expected a mapping of key: value");
  }
}

bool FieldReader::has(const std::string& key) const { return node_ && node_[key]; }

FieldReader FieldReader::child(const std::string& key) {
  used_.insert(key);
  return FieldReader(node_ ? node_[key] : YAML::Node(), context_ + "." + key);
}

YAML::Node FieldReader::raw(const std::string& key) {
  used_.insert(key);
  return node_ ? node_[key] : YAML::Node();
}

void FieldReader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  std::ostringstream unknown;
  int count = 0;
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (!used_.count(key)) unknown << (count++ ? ", " : "") << key;
  }
  if (count > 0) {
    std::ostringstream known;
    int i = 0;
    for (const auto& k : used_) known << (i++ ? ", " : "") << k;
    throw ConfigError(context_ + ": unknown key(s): " + unknown.str() + " (known: " + known.str() +
                      ")");
  }
}

std::string FieldReader::scalar_text(const std::string& key) const {
  const YAML::Node value = node_[key];
  if (value.IsScalar()) return value.Scalar();
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace mact::common
