// The `service:` block (common/dds/service_config.h): defaults, a key read,
// out-of-range values and unknown keys refused with the key's name.
#include "common/dds/service_config.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "common/util/config_error.h"

namespace mact::common::dds {
namespace {

ServiceConfig read(const std::string& text) {
  FieldReader root(YAML::Load(text), "t.yaml");
  return read_service_config(root);
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ServiceConfigTest, StagingHighWaterDefaultsTo256AndIsReadAndChecked) {
  EXPECT_EQ(read("{}").staging_high_water, 256);
  EXPECT_EQ(read("service: {staging_high_water: 32}").staging_high_water, 32);
  EXPECT_NE(error_of("service: {staging_high_water: 0}").find("staging_high_water"), std::string::npos);
  EXPECT_NE(error_of("service: {staging_high_water: many}").find("staging_high_water"), std::string::npos);
  EXPECT_NE(error_of("service: {staging_high_watr: 32}").find("staging_high_watr"), std::string::npos);
}

}  // namespace
}  // namespace mact::common::dds
