#include "common/baselines/baselines_config.h"

namespace mact::common {

BaselinesConfig load_baselines_config(const std::string& path) {
  const YAML::Node node = load_yaml_file(path);
  FieldReader root(node, path);
  BaselinesConfig config;
  FieldReader apf = root.child("apf");
  config.apf = apf_config_from_yaml(apf);
  FieldReader orca = root.child("orca");
  config.orca = orca_config_from_yaml(orca);
  root.finish();
  return config;
}

}  // namespace mact::common
