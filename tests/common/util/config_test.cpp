#include <gtest/gtest.h>

#include "common/util/yaml_fields.h"

namespace mact::common {
namespace {

TEST(FieldReaderTest, ReadsKnownKeysAndKeepsDefaults) {
  const YAML::Node node = YAML::Load("radius: 0.25\ncount: 7\n");
  FieldReader reader(node, "test.yaml:arena");
  double radius = 1.0;
  int count = 0;
  double missing = 3.5;
  reader.read("radius", radius);
  reader.read("count", count);
  reader.read("missing", missing);
  reader.finish();
  EXPECT_DOUBLE_EQ(radius, 0.25);
  EXPECT_EQ(count, 7);
  EXPECT_DOUBLE_EQ(missing, 3.5);
}

TEST(FieldReaderTest, UnknownKeyIsNamed) {
  const YAML::Node node = YAML::Load("radius: 0.25\nradiuss: 1\n");
  FieldReader reader(node, "test.yaml:arena");
  double radius = 0;
  reader.read("radius", radius);
  try {
    reader.finish();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("radiuss"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.yaml:arena"), std::string::npos) << e.what();
  }
}

TEST(FieldReaderTest, BadTypeNamesFieldAndValue) {
  const YAML::Node node = YAML::Load("count: many\n");
  FieldReader reader(node, "cfg");
  int count = 0;
  try {
    reader.read("count", count);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cfg.count = 'many'"), std::string::npos) << e.what();
  }
}

TEST(RequireTest, NegativeRadiusIsRejectedWithFieldName) {
  try {
    require_positive("arena", "agent_radius", -0.04);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("arena.agent_radius = -0.04"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(require_positive("arena", "agent_radius", 0.04));
  EXPECT_THROW(require_in_range("a", "b", 1.5, 0.0, 1.0), ConfigError);
  EXPECT_NO_THROW(require_in_range("a", "b", 1.0, 0.0, 1.0));
}

}  // namespace
}  // namespace mact::common
