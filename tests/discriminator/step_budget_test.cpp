#include "discriminator/discriminator_service.h"

#include <gtest/gtest.h>

namespace mact::discriminator {
namespace {

// Steps taken while the budget says one is due, as the service's loop does.
std::int64_t take_due_steps(const StepBudget& budget, std::int64_t steps) {
  while (budget.due(steps)) ++steps;
  return steps;
}

TEST(StepBudgetTest, NothingIsDueBeforeTheLearnerIsHeardOf) {
  const StepBudget budget(4);
  EXPECT_FALSE(budget.due(0));
  EXPECT_EQ(budget.updates_seen(), 0u);
}

TEST(StepBudgetTest, OneStepPerEveryUpdatesFromAFreshLearner) {
  StepBudget budget(4);
  budget.observe(0);
  EXPECT_FALSE(budget.due(0));
  budget.observe(1);
  EXPECT_EQ(take_due_steps(budget, 0), 1);  // the in-process trainer steps at update 4; never behind by more
  budget.observe(400);
  EXPECT_EQ(take_due_steps(budget, 1), 100);
  budget.observe(401);
  EXPECT_EQ(take_due_steps(budget, 100), 101);
  // What mact/beta reports: the steps due, and the backlog the monitor shows.
  EXPECT_EQ(budget.steps_due(), 101);
  budget.observe(800);
  EXPECT_EQ(budget.steps_due(), 200);
  EXPECT_EQ(budget.behind(101), 99);
  EXPECT_EQ(budget.behind(250), 0);
}

TEST(StepBudgetTest, ASecondStageCountsOnlyItsOwnUpdates) {
  // The second stage's learner starts from a checkpoint with 299,008 updates:
  // the fresh discriminator must not take 74,752 steps at once to catch up.
  StepBudget budget(4);
  budget.observe(299'008);
  EXPECT_FALSE(budget.due(0));
  budget.observe(299'008 + 4'000);
  EXPECT_EQ(budget.updates_seen(), 4'000u);
  EXPECT_EQ(take_due_steps(budget, 0), 1'000);
}

TEST(StepBudgetTest, AnOlderCountDoesNotMoveTheBudgetBack) {
  StepBudget budget(2);
  budget.observe(10);
  budget.observe(30);
  budget.observe(20);  // a late sample of an earlier count
  EXPECT_EQ(budget.updates_seen(), 20u);
  EXPECT_EQ(take_due_steps(budget, 0), 10);
}

}  // namespace
}  // namespace mact::discriminator
