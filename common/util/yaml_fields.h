#pragma once
/// Strict reading of YAML mappings into config structs: every key must be
/// known, every value must parse; errors name the file, the field and the value.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/util/config_error.h"

namespace mact::common {

/// Loads a YAML file; throws ConfigError naming the file on I/O or parse errors.
///
/// Overlays: a file whose top-level mapping has `base: other.yaml` (a path
/// relative to the working directory, as every path in MACT's configs) is
/// that file with this one's keys laid over it by merge_yaml: mappings merge
/// key by key, a mapping over a list of named entries (`stages:`) patches
/// the entries it names, any other value (a number, a list, a string)
/// replaces the base's. Bases may have bases (a loop is an error). The result
/// is read as strictly as any config: an unknown key in an overlay is an
/// error naming it.
YAML::Node load_yaml_file(const std::string& path);

/// Lays `overlay` (a mapping) over `target` (a mapping, modified in place):
/// - a key whose value is a mapping in both merges key by key (recursively);
/// - a mapping laid over a list whose entries are all mappings with a `name`
///   (mact_train's `stages:`) patches the entries by name: each key of the
///   mapping names an entry and its value is merged into that entry as above,
///   the other entries and the order stay (a name the list does not hold, a
///   patch that is not a mapping or that sets `name` throws ConfigError);
///     stages:            # in an overlay on a file with stages stage1, stage2
///       stage2:
///         beta_solver: {beta_min: 0.4}
/// - any other value (a number, a string, a list, null) replaces the
///   target's: a list in the overlay replaces the whole list;
/// - keys only in `overlay` are added (deep copies).
/// `context` (e.g. "file.yaml:") starts the key path that errors name. The
/// one merge rule of MACT's configs: `base:` overlays and mact_train's
/// `stages:` both use it.
void merge_yaml(YAML::Node target, const YAML::Node& overlay, const std::string& context = "");

/// Reads the fields of one YAML mapping. Missing keys keep the struct's
/// default; finish() throws on keys that were never read (typos, unknown keys).
class FieldReader {
 public:
  /// `context` names where the mapping lives, e.g. "scenario.yaml:arena".
  FieldReader(const YAML::Node& node, std::string context);

  template <typename T>
  void read(const std::string& key, T& value) {
    used_.insert(key);
    if (!node_ || !node_[key]) return;
    try {
      value = node_[key].template as<T>();
    } catch (const YAML::Exception&) {
      throw ConfigError(context_ + "." + key + " = '" + scalar_text(key) +
                        "': cannot be read as the expected type");
    }
  }

  /// An optional field: set (to the parsed value) only when the key is
  /// present, otherwise left as it is.
  template <typename T>
  void read(const std::string& key, std::optional<T>& value) {
    if (!has(key)) {
      used_.insert(key);
      return;
    }
    T parsed{};
    read(key, parsed);
    value = parsed;
  }

  /// True when the key is present.
  bool has(const std::string& key) const;
  /// The sub-mapping at `key` (possibly null), marked as used.
  FieldReader child(const std::string& key);
  /// The raw node at `key`, marked as used.
  YAML::Node raw(const std::string& key);
  /// Throws ConfigError listing unknown keys.
  void finish() const;
  const std::string& context() const { return context_; }

 private:
  std::string scalar_text(const std::string& key) const;

  YAML::Node node_;
  std::string context_;
  std::set<std::string> used_;
};

}  // namespace mact::common
