// The actor's keys of a training config (actor/actor_service.h): the random
// warm-up is the training's, spread over its arenas, so that actors that
// together step num_arenas arenas take what one process takes.
#include <gtest/gtest.h>

#include "actor/actor_service.h"

namespace mact::actor {
namespace {

TEST(ActorConfigTest, AnActorTakesItsArenasShareOfTheWarmUp) {
  ActorServiceConfig config = load_actor_config("deploy/configs/reference_10.yaml");
  ASSERT_EQ(config.num_arenas, 4);
  ASSERT_EQ(config.warmup_env_steps, 2000);
  EXPECT_EQ(config.warmup_steps(), 2000) << "all the training's arenas in one actor: one process's warm-up";
  config.rollout.num_arenas = 2;  // mact_launch's two actors of cluster_10.yaml (--arenas 2)
  EXPECT_EQ(config.warmup_steps(), 1000);
  config.rollout.num_arenas = 1;
  EXPECT_EQ(config.warmup_steps(), 500);
  config.rollout.num_arenas = 3;
  EXPECT_EQ(config.warmup_steps(), 1500);
  config.rollout.num_arenas = 8;  // more arenas than the training's: each still gets 500 steps
  EXPECT_EQ(config.warmup_steps(), 4000);
  config.warmup_env_steps = 0;
  EXPECT_EQ(config.warmup_steps(), 0);
}

}  // namespace
}  // namespace mact::actor
