#include "learner/rate_limiter.h"

#include <gtest/gtest.h>

#include "common/util/config_error.h"

namespace mact::learner {
namespace {

RateLimiterConfig config(double spi, std::int64_t min_size, double error_buffer) {
  RateLimiterConfig c;
  c.samples_per_insert = spi;
  c.min_size_to_sample = min_size;
  c.error_buffer = error_buffer;
  return c;
}

TEST(RateLimiterTest, BelowMinSizeInsertsPassAndUpdatesWait) {
  RateLimiter limiter(config(0.1, 1000, 50));
  for (int k = 0; k < 19; ++k) {
    EXPECT_TRUE(limiter.can_insert());
    EXPECT_FALSE(limiter.can_update());
    limiter.inserted(50);
  }
  EXPECT_EQ(limiter.inserts(), 950);
  EXPECT_FALSE(limiter.can_update());
  limiter.inserted(50);
  EXPECT_TRUE(limiter.can_update());
}

// Reverb's band: after min_size, updates may run error_buffer ahead of
// spi * (inserts - min_size), inserts may run error_buffer / spi ahead.
TEST(RateLimiterTest, UpdatesStopAtTheUpperEdgeOfTheBand) {
  RateLimiter limiter(config(0.1, 1000, 50));
  limiter.inserted(1000);
  int updates = 0;
  while (limiter.can_update()) {
    limiter.updated();
    ++updates;
  }
  EXPECT_EQ(updates, 50);  // diff - 1 >= 100 - 50 while samples <= 49
  limiter.inserted(10);    // one more update's worth
  EXPECT_TRUE(limiter.can_update());
  limiter.updated();
  EXPECT_FALSE(limiter.can_update());
}

TEST(RateLimiterTest, InsertsStopAtTheLowerEdgeOfTheBand) {
  RateLimiter limiter(config(0.1, 1000, 50));
  limiter.inserted(1000);
  int chunks = 0;
  while (limiter.can_insert()) {
    limiter.inserted(10);
    ++chunks;
  }
  // diff = 0.1 * inserts <= 100 + 50 allows inserts up to 1500: 50 chunks, the
  // 51st is taken at exactly the edge.
  EXPECT_EQ(chunks, 51);
  EXPECT_EQ(limiter.inserts(), 1510);
  limiter.updated(2);
  EXPECT_TRUE(limiter.can_insert());
}

// A producer far faster than the consumer: the ratio converges to the target.
TEST(RateLimiterTest, KeepsTheRatioWhateverTheSpeeds) {
  for (const int inserts_per_round : {1, 50, 500}) {
    RateLimiter limiter(config(0.1, 1000, 100));
    for (int round = 0; round < 20000; ++round) {
      for (int k = 0; k < inserts_per_round && limiter.can_insert(); ++k) limiter.inserted(50);
      if (limiter.can_update()) limiter.updated();
    }
    const double owed = 0.1 * static_cast<double>(limiter.inserts() - 1000);
    EXPECT_NEAR(static_cast<double>(limiter.samples()), owed, 100.0 + 5.0) << inserts_per_round;
    EXPECT_GT(limiter.samples(), 1000) << inserts_per_round;
  }
}

TEST(RateLimiterTest, ConfigIsValidated) {
  EXPECT_THROW(RateLimiter(config(0.0, 1000, 50)), common::ConfigError);
  EXPECT_THROW(RateLimiter(config(0.1, 0, 50)), common::ConfigError);
  EXPECT_THROW(RateLimiter(config(0.1, 1000, 0.5)), common::ConfigError);
  try {
    RateLimiter limiter(config(-1.0, 1000, 50));
    FAIL();
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("samples_per_insert"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mact::learner
