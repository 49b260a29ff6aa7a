#pragma once
/// The E-puck2 Wi-Fi protocol (the robot's "advanced sercom" over TCP, port
/// 1000), command side: the 21-byte actuator packet and the conversion from a
/// wheel surface speed (m/s) to the firmware's motor steps per second.
///
/// | byte  | field                                                            |
/// |-------|------------------------------------------------------------------|
/// | 0     | 0x80: actuator packet                                            |
/// | 1     | request bits (bit 0 camera image, bit 1 sensors; 0: no reply)    |
/// | 2     | settings (bit 0 calibrate IR, bit 1 onboard obstacle avoidance   |
/// |       | off, bit 2 motor position instead of speed; 0: speeds)           |
/// | 3, 4  | left motor speed, int16 little-endian, steps/s                   |
/// | 5, 6  | right motor speed, int16 little-endian, steps/s                  |
/// | 7     | LEDs 0-3 (bits 0-3), body LED (bit 4), front LED (bit 5)         |
/// | 8-19  | RGB LEDs 2, 4, 6, 8: red, green, blue each, 0-100                |
/// | 20    | sound (0: none)                                                  |
///
/// A wheel turns once per 1000 steps; with its 0.0205 m radius one step/s is
/// 2 pi 0.0205 / 1000 m/s, and the firmware's limit of 1100 steps/s is
/// 0.1417 m/s (v_max = 0.14 m/s is 1087 steps/s).
///
///   EpuckCommand cmd;
///   cmd.left_steps = speed_to_steps(0.1, config);
///   const EpuckPacket bytes = encode(cmd);   // send(fd, bytes.data(), bytes.size(), 0)

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace mact::gateway {

inline constexpr std::uint8_t kActuatorHeader = 0x80;
inline constexpr std::size_t kPacketSize = 21;
/// The firmware's motor speed limit, steps per second.
inline constexpr int kFirmwareMaxSteps = 1100;
/// The TCP port an E-puck2 listens on.
inline constexpr int kEpuckTcpPort = 1000;

using EpuckPacket = std::array<std::uint8_t, kPacketSize>;

struct EpuckConfig {
  /// Wheel radius, metres.
  double wheel_radius = 0.0205;
  /// Motor steps per wheel revolution.
  int steps_per_revolution = 1000;
  /// Clamp on the commanded speed, steps/s; in [1, kFirmwareMaxSteps].
  int max_steps_per_second = kFirmwareMaxSteps;

  /// Throws ConfigError naming `context`.field.
  void validate(const std::string& context) const;
};

/// One actuator command.
struct EpuckCommand {
  std::uint8_t request = 0;
  std::uint8_t settings = 0;
  std::int16_t left_steps = 0;
  std::int16_t right_steps = 0;
  std::uint8_t leds = 0;
  std::array<std::uint8_t, 12> rgb{};
  std::uint8_t sound = 0;

  bool operator==(const EpuckCommand&) const = default;
};

/// Wheel surface speed (m/s, forward positive) to steps/s: rounded to the
/// nearest step, clamped to +-config.max_steps_per_second. NaN gives 0.
std::int16_t speed_to_steps(double wheel_speed, const EpuckConfig& config);
/// Steps/s to wheel surface speed, m/s (no clamp).
double steps_to_speed(int steps_per_second, const EpuckConfig& config);

/// The 21 bytes of `command`.
EpuckPacket encode(const EpuckCommand& command);
/// Parses 21 bytes; nullopt unless byte 0 is kActuatorHeader.
std::optional<EpuckCommand> decode(std::span<const std::uint8_t, kPacketSize> bytes);

}  // namespace mact::gateway
