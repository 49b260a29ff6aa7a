// The discriminator's config: its progress period is the trainer's key, and checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/util/config_error.h"
#include "discriminator/discriminator_service.h"
#include "tests/common/process/process_test_util.h"

namespace mact::discriminator {
namespace {

// Run from the repository root (the tests' working directory).
const std::string kReference = (std::filesystem::current_path() / "deploy/configs/reference_10.yaml").string();

TEST(DiscriminatorConfigTest, ReadsTheReferenceConfigWithTheTrainersProgressPeriod) {
  const DiscriminatorServiceConfig c = load_discriminator_config(kReference);
  EXPECT_DOUBLE_EQ(c.progress_seconds, 10.0);  // the reference config's, the trainer's key
  EXPECT_EQ(c.discriminator_every, 4);
}

TEST(DiscriminatorConfigTest, ANonPositiveProgressPeriodIsRefusedByName) {
  process::testing::ScratchDir dir("mact_discriminator_config");
  for (const std::string value : {"0", "-1"}) {
    const std::string path = dir.file("progress_" + value + ".yaml");
    std::ofstream(path) << "base: " << kReference << "\n"
                        << "progress_seconds: " << value << "\n";
    try {
      load_discriminator_config(path);
      ADD_FAILURE() << "progress_seconds " << value << " accepted";
    } catch (const common::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("progress_seconds"), std::string::npos) << e.what();
    }
  }
  const std::string path = dir.file("progress_2.yaml");
  std::ofstream(path) << "base: " << kReference << "\nprogress_seconds: 2.5\n";
  EXPECT_DOUBLE_EQ(load_discriminator_config(path).progress_seconds, 2.5);
}

}  // namespace
}  // namespace mact::discriminator
