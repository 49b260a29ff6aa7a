#include "gateway/epuck_protocol.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

TEST(EpuckProtocolTest, PacketBytesEqualGoldenBytes) {
  EpuckCommand cmd;
  cmd.left_steps = 500;     // 0x01F4
  cmd.right_steps = -300;   // 0xFED4
  cmd.leds = 0x21;
  cmd.rgb = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 100};
  cmd.sound = 2;
  const EpuckPacket golden = {0x80, 0x00, 0x00, 0xF4, 0x01, 0xD4, 0xFE, 0x21, 1, 2, 3,
                              4,    5,    6,    7,    8,    9,    10,   11,   100, 2};
  EXPECT_EQ(encode(cmd), golden);
  const auto back = decode(golden);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, cmd);
}

TEST(EpuckProtocolTest, StopPacketIsHeaderAndZeros) {
  EpuckPacket zero{};
  zero[0] = 0x80;
  EXPECT_EQ(encode(EpuckCommand{}), zero);
}

TEST(EpuckProtocolTest, DecodeRefusesAnotherHeader) {
  EpuckPacket bytes = encode(EpuckCommand{});
  bytes[0] = 0x02;
  EXPECT_FALSE(decode(bytes));
}

TEST(EpuckProtocolTest, SpeedToStepsUsesWheelRadiusAndClamps) {
  const EpuckConfig config;
  // v_max = 0.14 m/s: 0.14 / (2 pi 0.0205) * 1000 = 1086.9 steps/s.
  EXPECT_EQ(speed_to_steps(0.14, config), 1087);
  EXPECT_EQ(speed_to_steps(-0.14, config), -1087);
  EXPECT_EQ(speed_to_steps(0.0, config), 0);
  EXPECT_EQ(speed_to_steps(1.0, config), 1100) << "clamped to the firmware's limit";
  EXPECT_EQ(speed_to_steps(-1.0, config), -1100);
  EXPECT_EQ(speed_to_steps(std::numeric_limits<double>::quiet_NaN(), config), 0);
  EXPECT_EQ(speed_to_steps(std::numeric_limits<double>::infinity(), config), 0);
  EpuckConfig slow;
  slow.max_steps_per_second = 600;
  EXPECT_EQ(speed_to_steps(0.14, slow), 600);
  EXPECT_NEAR(steps_to_speed(1087, config), 0.14, 1e-4);
  EXPECT_NEAR(steps_to_speed(1000, config), 2.0 * 3.14159265358979 * 0.0205, 1e-9);
}

TEST(EpuckProtocolTest, ConfigAboveTheFirmwareLimitIsRefused) {
  EpuckConfig config;
  config.max_steps_per_second = 1200;
  EXPECT_THROW(config.validate("epuck"), common::ConfigError);
  config.max_steps_per_second = 1100;
  EXPECT_NO_THROW(config.validate("epuck"));
}

}  // namespace
}  // namespace mact::gateway
