#include "gateway/mocap_frame.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

constexpr double kPi = std::numbers::pi;
using Quaternion = std::array<double, 4>;  // x, y, z, w

/// Hamilton product a * b (apply b, then a).
Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  const auto [ax, ay, az, aw] = a;
  const auto [bx, by, bz, bw] = b;
  return {aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
          aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz};
}
Quaternion about_x(double angle) { return {std::sin(0.5 * angle), 0, 0, std::cos(0.5 * angle)}; }
Quaternion about_y(double angle) { return {0, std::sin(0.5 * angle), 0, std::cos(0.5 * angle)}; }

std::optional<double> yaw_of(const Quaternion& q) { return yaw_from_quaternion(q[0], q[1], q[2], q[3]); }

TEST(MocapFrameTest, YawQuaternionRoundTrip) {
  for (double yaw = -3.0 * kPi; yaw <= 3.0 * kPi; yaw += 0.37) {
    const Quaternion q = quaternion_from_yaw(yaw);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-15);
    const std::optional<double> back = yaw_of(q);
    ASSERT_TRUE(back);
    // Compared modulo 2 pi: at yaw = -3 pi rounding may land either side of -pi.
    EXPECT_NEAR(std::remainder(*back - yaw, 2.0 * kPi), 0.0, 1e-12) << yaw;
    EXPECT_GT(*back, -kPi);
    EXPECT_LE(*back, kPi);
    // -q is the same rotation.
    const std::optional<double> negated = yaw_from_quaternion(-q[0], -q[1], -q[2], -q[3]);
    ASSERT_TRUE(negated);
    EXPECT_NEAR(*negated, *back, 1e-12);
  }
  EXPECT_DOUBLE_EQ(*yaw_of(quaternion_from_yaw(-kPi)), kPi) << "(-pi, pi]: -pi is pi";
  EXPECT_DOUBLE_EQ(*yaw_of(quaternion_from_yaw(kPi)), kPi);
  const Quaternion half = quaternion_from_yaw(kPi / 2);
  EXPECT_NEAR(half[2], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(half[3], std::sqrt(0.5), 1e-15);
}

TEST(MocapFrameTest, SmallRollAndPitchLeaveTheYaw) {
  // Yaw-pitch-roll (ZYX, body order): the yaw is exactly the first angle.
  for (const double yaw : {-2.9, -1.0, 0.0, 0.4, 3.1}) {
    for (const double tilt : {-0.1, 0.05, 0.1}) {
      const Quaternion q =
          multiply(quaternion_from_yaw(yaw), multiply(about_y(tilt), about_x(-0.7 * tilt)));
      EXPECT_NEAR(*yaw_of(q), yaw, 1e-12) << yaw << " " << tilt;
    }
  }
  // Rolled about the world x axis after the yaw: the body +x axis is
  // (cos 0.7, sin 0.7 cos 0.1, sin 0.7 sin 0.1), heading atan2(sin 0.7 cos 0.1, cos 0.7)
  // = atan(0.641000 / 0.764842) = 0.69754 rad (by hand), not 0.7.
  const Quaternion rolled = multiply(about_x(0.1), quaternion_from_yaw(0.7));
  EXPECT_NEAR(*yaw_of(rolled), std::atan2(std::sin(0.7) * std::cos(0.1), std::cos(0.7)), 1e-12);
  EXPECT_NEAR(*yaw_of(rolled), 0.69754, 1e-5);
}

TEST(MocapFrameTest, NonUnitZeroAndNonFiniteQuaternions) {
  const Quaternion q = quaternion_from_yaw(1.2);
  EXPECT_NEAR(*yaw_from_quaternion(3 * q[0], 3 * q[1], 3 * q[2], 3 * q[3]), 1.2, 1e-12);
  EXPECT_NEAR(*yaw_from_quaternion(1e-3 * q[0], 0, 1e-3 * q[2], 1e-3 * q[3]), 1.2, 1e-12);
  EXPECT_NEAR(*yaw_from_quaternion(0, 0, 1e300 * q[2], 1e300 * q[3]), 1.2, 1e-12)
      << "no overflow in the squares";
  // (0, 0, 1, 1): not unit, 90 degrees about z.
  EXPECT_NEAR(*yaw_from_quaternion(0, 0, 1, 1), kPi / 2, 1e-12);
  EXPECT_FALSE(yaw_from_quaternion(0, 0, 0, 0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(yaw_from_quaternion(nan, 0, 0, 1));
  EXPECT_FALSE(yaw_from_quaternion(0, 0, inf, 1));
  // Pitched 90 degrees: the body +x axis points down, no heading.
  const Quaternion vertical = about_y(kPi / 2);
  EXPECT_FALSE(yaw_of(vertical));
}

TEST(MocapFrameTest, TransformRotatesScalesThenOffsets) {
  MocapFrameTransform t;
  t.offset_x = 0.5;
  t.offset_y = -0.25;
  t.rotation = kPi / 2;
  t.scale = 0.001;
  // (1000, 200) mm -> (1, 0.2) m -> rotated 90 degrees: (-0.2, 1) -> + offset: (0.3, 0.75).
  const common::Vec2 p = to_arena(t, 1000.0, 200.0);
  EXPECT_NEAR(p.x, 0.3, 1e-12);
  EXPECT_NEAR(p.y, 0.75, 1e-12);
  EXPECT_NEAR(yaw_to_arena(t, 0.3), 0.3 + kPi / 2, 1e-12);
  // 3.0 + pi/2 = 4.5708 -> 4.5708 - 2 pi = -1.71239.
  EXPECT_NEAR(yaw_to_arena(t, 3.0), -1.712389, 1e-6);

  MocapFrameTransform thirty;
  thirty.rotation = kPi / 6;
  thirty.offset_x = -0.1;
  // (1, 0) -> (cos 30, sin 30) = (0.866025, 0.5), then (-0.1, 0) added.
  const common::Vec2 q = to_arena(thirty, 1.0, 0.0);
  EXPECT_NEAR(q.x, 0.766025, 1e-6);
  EXPECT_NEAR(q.y, 0.5, 1e-12);
  // (0, 2) -> (-2 sin 30, 2 cos 30) = (-1, 1.732051) + (-0.1, 0).
  const common::Vec2 r = to_arena(thirty, 0.0, 2.0);
  EXPECT_NEAR(r.x, -1.1, 1e-12);
  EXPECT_NEAR(r.y, 1.732051, 1e-6);

  const MocapFrameTransform identity;
  const common::Vec2 same = to_arena(identity, 0.123, -0.456);
  EXPECT_EQ(same.x, 0.123);
  EXPECT_EQ(same.y, -0.456);
  EXPECT_DOUBLE_EQ(yaw_to_arena(identity, -kPi), kPi);
}

TEST(MocapFrameTest, ReadsTheFrameSection) {
  const YAML::Node node =
      YAML::Load("frame:\n  offset: [0.012, -0.004]\n  rotation_deg: 90\n  scale: 0.001\n");
  common::FieldReader root(node, "gateway.yaml");
  common::FieldReader frame = root.child("frame");
  MocapFrameTransform t;
  read_mocap_frame(frame, t);
  root.finish();
  EXPECT_DOUBLE_EQ(t.offset_x, 0.012);
  EXPECT_DOUBLE_EQ(t.offset_y, -0.004);
  EXPECT_NEAR(t.rotation, kPi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(t.scale, 0.001);

  // Missing keys keep the defaults.
  const YAML::Node partial = YAML::Load("rotation_deg: -45\n");
  common::FieldReader reader(partial, "f");
  MocapFrameTransform u;
  read_mocap_frame(reader, u);
  EXPECT_NEAR(u.rotation, -kPi / 4, 1e-15);
  EXPECT_EQ(u.offset_x, 0.0);
  EXPECT_EQ(u.scale, 1.0);
}

std::string read_error(const std::string& yaml) {
  const YAML::Node node = YAML::Load(yaml);
  common::FieldReader reader(node, "gw.yaml:frame");
  MocapFrameTransform t;
  try {
    read_mocap_frame(reader, t);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MocapFrameTest, BadFrameSectionsAreRefusedNamingTheField) {
  EXPECT_NE(read_error("offset: [0, 0]\nrotation: 1\n").find("rotation"), std::string::npos)
      << "unknown key (radians are rotation_deg in the file)";
  EXPECT_NE(read_error("offset: [1, 2, 3]\n").find("gw.yaml:frame.offset"), std::string::npos);
  EXPECT_NE(read_error("offset: 0.5\n").find("gw.yaml:frame.offset"), std::string::npos);
  EXPECT_NE(read_error("offset: [a, 1]\n").find("gw.yaml:frame.offset"), std::string::npos);
  EXPECT_NE(read_error("offset: [.nan, 1]\n").find("gw.yaml:frame.offset[0]"), std::string::npos);
  EXPECT_NE(read_error("scale: 0\n").find("gw.yaml:frame.scale"), std::string::npos);
  EXPECT_NE(read_error("scale: -0.001\n").find("gw.yaml:frame.scale"), std::string::npos);
  EXPECT_NE(read_error("rotation_deg: .inf\n").find("gw.yaml:frame.rotation_deg"),
            std::string::npos);
  EXPECT_EQ(read_error("scale: 0.001\n"), "");
}

}  // namespace
}  // namespace mact::gateway
