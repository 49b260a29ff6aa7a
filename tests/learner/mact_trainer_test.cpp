// MACT through the in-process trainer (learner/local_trainer.h) on a short
// run: the energy model, the beta solver, the mixup and the slot guard all act,
// with numbers - a relative tolerance binds (beta leaves 1, M = rho x E_1), the
// reference's absolute M = 0.1 never does (beta stays exactly 1, section 6a of
// docs/RESULTS.md), the slot guard leaves part of the mixed samples unmixed,
// and plain SAC runs no discriminator and mixes nothing.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "learner/local_trainer.h"
#include "tests/common/process/process_test_util.h"

namespace mact::learner {
namespace {

class MactTrainerTest : public ::testing::Test {
 protected:
  // The 5-agent scenario (cylinders: slots change occupants), short episodes,
  // small networks: a few seconds.
  TrainerConfig config(const std::string& name, const std::string& extra) {
    const std::string path = dir_.file(name + ".yaml");
    std::ofstream(path) << "base: deploy/configs/reference_5.yaml\n"
                           "output_dir: " << dir_.file(name) << "\n"
                           "seed: 3\nnum_arenas: 2\nenv_steps: 2400\nwarmup_env_steps: 300\nlearning_starts: 500\n"
                           "updates_per_env_step: 0.25\neval_every: 1200\neval_episodes: 2\nprogress_seconds: 60\n"
                           "sac:\n  hidden_sizes: [32, 32]\n  batch_size: 64\n"
                           "energy_model:\n  hidden_sizes: [32, 32]\n"
                        << extra;
    return load_trainer_config(path);
  }

  struct Outcome {
    std::vector<CurvePoint> curve;
    std::int64_t discriminator_steps = 0;
    float beta = 0.0f;
    float energy = 0.0f;
    float reference_energy = 0.0f;
    float tolerance = 0.0f;
    LearnerCounters counters;
  };

  Outcome run(const TrainerConfig& c) {
    LocalTrainer trainer(c);
    Outcome out;
    trainer.run([&](const CurvePoint& p) { out.curve.push_back(p); });
    const common::DiscriminatorCore& d = trainer.discriminator();
    out.discriminator_steps = d.steps();
    out.beta = d.beta();
    out.energy = d.last_energy();
    out.reference_energy = d.last_reference_energy();
    out.tolerance = d.tolerance();
    out.counters = trainer.learner_counters();
    return out;
  }

  process::testing::ScratchDir dir_{"mact_trainer_test"};
};

TEST_F(MactTrainerTest, RelativeToleranceBindsAndTheSlotGuardActs) {
  const TrainerConfig c = config("relative", "mixup:\n  max_slot_jump: 0.25\n"
                                             "beta_solver:\n  relative_tolerance: 0.5\n  relative_learning_rate: 0.01\n");
  const Outcome out = run(c);
  ASSERT_FALSE(out.curve.empty());
  const std::int64_t updates = out.curve.back().updates;
  ASSERT_GT(updates, 200);
  // One energy-model step and one beta step every discriminator_every updates.
  EXPECT_EQ(out.discriminator_steps, updates / c.discriminator_every);
  // beta left 1 and stayed above its floor; the curve reports the solver's beta.
  EXPECT_LT(out.beta, 0.9f);
  EXPECT_GT(out.beta, c.beta_solver.beta_min);
  EXPECT_FLOAT_EQ(static_cast<float>(out.curve.back().beta), out.beta);
  // M = rho x E_1 of the last step's pairs; the energies are real measurements.
  ASSERT_GT(out.reference_energy, 0.0f);
  EXPECT_TRUE(std::isfinite(out.energy));
  EXPECT_GT(out.energy, 0.0f);
  EXPECT_NEAR(out.tolerance, 0.5f * out.reference_energy, 1e-6f * out.reference_energy);
  // Every SAC batch row is drawn for mixup; the guard leaves a share unmixed.
  EXPECT_EQ(out.counters.mixed_rows, updates * c.sac.batch_size);
  EXPECT_GT(out.counters.unmixed_rows, 0);
  EXPECT_LT(out.counters.unmixed_rows, out.counters.mixed_rows / 2);
}

TEST_F(MactTrainerTest, TheReferenceAbsoluteToleranceNeverBindsHere) {
  const TrainerConfig c = config("absolute", "");
  ASSERT_FALSE(c.beta_solver.relative());
  ASSERT_EQ(c.beta_solver.tolerance, 0.1f);
  const Outcome out = run(c);
  const std::int64_t updates = out.curve.back().updates;
  EXPECT_EQ(out.discriminator_steps, updates / c.discriminator_every);
  EXPECT_GT(out.discriminator_steps, 50);
  // The energy on this observation scale is orders of magnitude below 0.1.
  EXPECT_GT(out.energy, 0.0f);
  EXPECT_LT(out.energy, 1e-2f);
  EXPECT_EQ(out.beta, 1.0f);
  EXPECT_EQ(out.tolerance, 0.1f);
  EXPECT_EQ(out.reference_energy, 0.0f);  // measured in relative mode only
  // No guard: every drawn row is mixed.
  EXPECT_GT(out.counters.mixed_rows, 0);
  EXPECT_EQ(out.counters.unmixed_rows, 0);
}

TEST_F(MactTrainerTest, PlainSacRunsNoDiscriminatorAndMixesNothing) {
  TrainerConfig c = config("sac", "beta_solver:\n  relative_tolerance: 0.5\n");
  c.algorithm = Algorithm::kSac;
  const Outcome out = run(c);
  EXPECT_GT(out.curve.back().updates, 200);
  EXPECT_EQ(out.discriminator_steps, 0);
  EXPECT_EQ(out.counters.mixed_rows, 0);
  EXPECT_EQ(out.curve.back().beta, 0.0);
}

}  // namespace
}  // namespace mact::learner
