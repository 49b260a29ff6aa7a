#include <gtest/gtest.h>
#include <cstdio>
#include <string>
#include "common/rollout/rollout.h"
#include "common/replay/continuous_buffer.h"
#include "common/sim/scenario_config.h"
#include "common/util/rng.h"
namespace mact {
TEST(Probe, ChunkLengthBuffers) {
  common::ScenarioConfig sc = common::load_scenario_config("deploy/configs/scenario_10.yaml");
  for (int chunk : {1, 50}) {
    common::RolloutConfig rc; rc.num_arenas = 4; rc.chunk_length = chunk; rc.seed = 1;
    common::Rollout ro(sc, rc);
    common::ContinuousBufferConfig bc; bc.capacity = 1000000; bc.obs_dim = ro.obs_dim(); bc.act_dim = 2;
    common::ContinuousTransitionBuffer buf(bc);
    common::Rng rng(3);
    for (int s = 0; s < 20000; ++s) {
      ro.act_random(rng);
      ro.step(0);
      for (const auto& c : ro.ready_chunks()) buf.add_chunk(c);
      ro.clear_ready();
    }
    const auto& k = buf.counters();
    std::printf("chunk %d: size %s pairs %s segments %s breaks %s gaps %s\n", chunk,
                std::to_string(buf.size()).c_str(), std::to_string(buf.num_pairs()).c_str(), std::to_string(k.segments_started).c_str(),
                std::to_string(k.continuity_breaks).c_str(), std::to_string(k.gaps).c_str());
    common::TransitionBatch t, t1;
    double d = 0, dd = 0, nt = 0;
    for (int rep = 0; rep < 200; ++rep) {
      buf.sample_pairs(256, rng, t, t1);
      d += (t.next_obs - t1.obs).cwiseAbs().sum();
      dd += (t1.obs - t.obs).cwiseAbs().sum();
      nt += t.terminal.sum();
    }
    std::printf("  |next_obs(t) - obs(t1)| %.6g  |obs(t1)-obs(t)| %.6g terminals %.0f\n", d, dd, nt);
  }
}
}  // namespace mact
