#include "common/util/yaml_fields.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace mact::common {

namespace {

YAML::Node parse_yaml_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ConfigError(path + ": cannot open file");
  YAML::Node node;
  try {
    node = YAML::Load(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": YAML parse error: " + e.what());
  }
  // An empty file (or one of comments only) would run every default without
  // a word; `{}` says so on purpose.
  if (!node || node.IsNull()) {
    throw ConfigError(path + ": empty (no keys); write {} to mean \"all defaults\"");
  }
  return node;
}

}  // namespace

namespace {

std::string join_key(const std::string& context, const std::string& key) {
  if (context.empty()) return key;
  return context.back() == ':' ? context + key : context + "." + key;
}

// A non-empty list whose entries are all mappings with a scalar `name`
// (mact_train's `stages:`): what a mapping in an overlay patches by name.
bool is_named_list(const YAML::Node& list) {
  if (!list.IsSequence() || list.size() == 0) return false;
  for (const YAML::Node& item : list) {
    if (!item.IsMap() || !item["name"] || !item["name"].IsScalar()) return false;
  }
  return true;
}

void patch_named_list(YAML::Node list, const YAML::Node& patches, const std::string& where) {
  for (const auto& entry : patches) {
    const std::string name = entry.first.as<std::string>();
    const std::string at = join_key(where, name);
    std::size_t match = 0;
    while (match < list.size() && list[match]["name"].as<std::string>() != name) ++match;
    if (match == list.size()) {
      std::string names;
      for (const YAML::Node& item : list) names += (names.empty() ? "" : ", ") + item["name"].as<std::string>();
      throw ConfigError(at + ": no entry named '" + name + "' to patch (the base's " + where +
                        " are: " + names + "); a list replaces the whole list");
    }
    if (!entry.second.IsMap()) {
      throw ConfigError(at + ": must be a mapping of the keys it changes in '" + name + "'");
    }
    if (entry.second["name"]) throw ConfigError(at + ".name: a patch cannot rename its entry");
    merge_yaml(list[match], entry.second, at);
  }
}

}  // namespace

void merge_yaml(YAML::Node target, const YAML::Node& overlay, const std::string& context) {
  for (const auto& entry : overlay) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node& value = entry.second;
    const YAML::Node& existing = static_cast<const YAML::Node&>(target)[key];
    if (value.IsMap() && existing && existing.IsMap()) {
      merge_yaml(target[key], value, join_key(context, key));
    } else if (value.IsMap() && existing && is_named_list(existing)) {
      patch_named_list(target[key], value, join_key(context, key));
    } else {
      target[key] = YAML::Clone(value);
    }
  }
}

namespace {

YAML::Node load_with_base(const std::string& path, std::vector<std::string>& chain) {
  if (std::find(chain.begin(), chain.end(), path) != chain.end() || chain.size() >= 16) {
    std::string cycle;
    for (const std::string& p : chain) cycle += p + " -> ";
    throw ConfigError(path + ": base chain loops or is deeper than 16: " + cycle + path);
  }
  chain.push_back(path);
  YAML::Node node = parse_yaml_file(path);
  if (!node.IsMap() || !node["base"]) return node;
  const YAML::Node base_key = node["base"];
  if (!base_key.IsScalar() || base_key.as<std::string>().empty()) {
    throw ConfigError(path + ".base: must be the path of a YAML file");
  }
  const std::string base_path = base_key.as<std::string>();
  YAML::Node merged = YAML::Clone(load_with_base(base_path, chain));
  if (!merged.IsMap()) throw ConfigError(path + ".base = '" + base_path + "': not a mapping of key: value");
  node.remove("base");
  merge_yaml(merged, node, path + ":");
  return merged;
}

}  // namespace

YAML::Node load_yaml_file(const std::string& path) {
  std::vector<std::string> chain;
  return load_with_base(path, chain);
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
