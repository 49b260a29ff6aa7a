#include <gtest/gtest.h>

#include "common/util/yaml_fields.h"

#include <fstream>

#include "common/sim/scenario_config.h"
#include "tests/common/process/process_test_util.h"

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
// Overlays: a config names a base file and holds only what it changes.
class OverlayTest : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_.file(name);
    std::ofstream(path) << text;
    return path;
  }
  process::testing::ScratchDir dir_{"mact_overlay_test"};
};

TEST_F(OverlayTest, MappingsMergeOtherValuesReplace) {
  const std::string base = write("base.yaml",
                                 "seed: 1\nenv_steps: 600000\nsac: {hidden_sizes: [128, 128], gamma: 0.99}\n"
                                 "list: [1, 2, 3]\n");
  const std::string mid = write("mid.yaml", "base: " + base + "\nsac: {gamma: 0.95}\nlist: [9]\n");
  const std::string top = write("top.yaml", "base: " + mid + "\nseed: 3\n");
  const YAML::Node node = load_yaml_file(top);
  EXPECT_FALSE(node["base"]) << "the base key is consumed";
  EXPECT_EQ(node["seed"].as<int>(), 3);
  EXPECT_EQ(node["env_steps"].as<int>(), 600000) << "kept from the base of the base";
  EXPECT_DOUBLE_EQ(node["sac"]["gamma"].as<double>(), 0.95);
  EXPECT_EQ(node["sac"]["hidden_sizes"].size(), 2u) << "a mapping merges key by key";
  ASSERT_EQ(node["list"].size(), 1u) << "a list replaces";
  EXPECT_EQ(node["list"][0].as<int>(), 9);
  // The base file itself is untouched by the merge.
  EXPECT_DOUBLE_EQ(load_yaml_file(base)["sac"]["gamma"].as<double>(), 0.99);
}

TEST_F(OverlayTest, UnknownKeyInAnOverlayIsStillAnErrorNamingIt) {
  const std::string top =
      write("bad.yaml", "base: deploy/configs/scenario_10.yaml\nagents: {num_agents: 5, radiuss: 1}\n");
  try {
    load_scenario_config(top);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("radiuss"), std::string::npos) << e.what();
  }
  const std::string good = write("five.yaml", "base: deploy/configs/scenario_10.yaml\nagents: {num_agents: 5}\n");
  const ScenarioConfig c = load_scenario_config(good);
  EXPECT_EQ(c.agents.num_agents, 5);
  EXPECT_DOUBLE_EQ(c.agents.v_max, 0.14) << "the rest from the base";
  EXPECT_EQ(c.arena.obstacles.size(), 5u);
}

TEST_F(OverlayTest, LoopsAndBadBasesAreErrors) {
  const std::string a = dir_.file("a.yaml");
  const std::string b = write("b.yaml", "base: " + a + "\nx: 1\n");
  write("a.yaml", "base: " + b + "\ny: 2\n");
  EXPECT_THROW(load_yaml_file(a), ConfigError);
  EXPECT_THROW(load_yaml_file(write("c.yaml", "base: [1, 2]\n")), ConfigError);
  EXPECT_THROW(load_yaml_file(write("d.yaml", "base: " + dir_.file("missing.yaml") + "\n")), ConfigError);
  EXPECT_THROW(load_yaml_file(write("e.yaml", "base: " + write("list.yaml", "[1, 2]\n") + "\n")), ConfigError);
}

// A mapping laid over a list of named entries (mact_train's `stages:`)
// patches the entries it names; everything else of the list stays.
TEST_F(OverlayTest, AMappingOverNamedEntriesPatchesThemByName) {
  const std::string base = write("staged.yaml",
                                 "seed: 1\nstages:\n"
                                 "  - {name: stage1, env_steps: 300000, beta_solver: {tolerance: 2.0e-5}}\n"
                                 "  - {name: stage2, env_steps: 150000, beta_solver: {tolerance: 3.0e-6, "
                                 "learning_rate: 300.0}}\n");
  const std::string top =
      write("patch.yaml", "base: " + base + "\nstages:\n  stage2:\n    beta_solver: {beta_min: 0.4}\n");
  const YAML::Node node = load_yaml_file(top);
  const YAML::Node stages = node["stages"];
  ASSERT_TRUE(stages.IsSequence());
  ASSERT_EQ(stages.size(), 2u) << "a patch keeps every entry";
  EXPECT_EQ(stages[0]["name"].as<std::string>(), "stage1") << "and their order";
  EXPECT_EQ(stages[0]["env_steps"].as<int>(), 300000);
  EXPECT_FALSE(stages[0]["beta_solver"]["beta_min"]) << "an entry not named is untouched";
  EXPECT_EQ(stages[1]["name"].as<std::string>(), "stage2");
  EXPECT_EQ(stages[1]["env_steps"].as<int>(), 150000);
  EXPECT_FLOAT_EQ(stages[1]["beta_solver"]["beta_min"].as<float>(), 0.4f) << "the patch's key is added";
  EXPECT_FLOAT_EQ(stages[1]["beta_solver"]["tolerance"].as<float>(), 3.0e-6f) << "the entry's own keys stay";
  EXPECT_FLOAT_EQ(stages[1]["beta_solver"]["learning_rate"].as<float>(), 300.0f);
  // A list still replaces the whole list.
  const YAML::Node replaced =
      load_yaml_file(write("list.yaml", "base: " + base + "\nstages:\n  - {name: only, env_steps: 10}\n"));
  ASSERT_EQ(replaced["stages"].size(), 1u);
  EXPECT_EQ(replaced["stages"][0]["name"].as<std::string>(), "only");
  // A name the base does not hold, a patch that is no mapping and a rename are
  // errors naming the file and the entry.
  const auto message = [&](const std::string& name, const std::string& text) {
    try {
      load_yaml_file(write(name, "base: " + base + "\n" + text));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string unknown = message("unknown.yaml", "stages:\n  stage3: {env_steps: 1}\n");
  EXPECT_NE(unknown.find("unknown.yaml:stages.stage3"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("stage1, stage2"), std::string::npos) << unknown;
  const std::string scalar = message("scalar.yaml", "stages:\n  stage2: 5\n");
  EXPECT_NE(scalar.find("scalar.yaml:stages.stage2: must be a mapping"), std::string::npos) << scalar;
  const std::string rename = message("rename.yaml", "stages:\n  stage2: {name: other}\n");
  EXPECT_NE(rename.find("rename.yaml:stages.stage2.name"), std::string::npos) << rename;
  // The base file itself is untouched by the patch.
  EXPECT_FALSE(load_yaml_file(base)["stages"][1]["beta_solver"]["beta_min"]);
}

// An empty file is a mistake (it would run every default silently), also as a
// base; `{}` means "all defaults" on purpose.
TEST_F(OverlayTest, AnEmptyFileIsAnErrorNamingIt) {
  for (const std::string text : {"", "\n", "# only a comment\n"}) {
    const std::string path = write("empty.yaml", text);
    try {
      load_yaml_file(path);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": empty"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_yaml_file(write("over_empty.yaml", "base: " + dir_.file("empty.yaml") + "\nx: 1\n")), ConfigError);
  EXPECT_TRUE(load_yaml_file(write("braces.yaml", "{}\n")).IsMap());
}

}  // namespace mact::common
