#include "gateway/epuck_protocol.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

void put_int16(EpuckPacket& bytes, std::size_t at, std::int16_t value) {
  const auto raw = static_cast<std::uint16_t>(value);
  bytes[at] = static_cast<std::uint8_t>(raw & 0xFFu);
  bytes[at + 1] = static_cast<std::uint8_t>(raw >> 8);
}

std::int16_t get_int16(std::span<const std::uint8_t, kPacketSize> bytes, std::size_t at) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(bytes[at] | (bytes[at + 1] << 8)));
}

double metres_per_step(const EpuckConfig& config) {
  return 2.0 * std::numbers::pi * config.wheel_radius / config.steps_per_revolution;
}

}  // namespace

void EpuckConfig::validate(const std::string& context) const {
  common::require_positive(context, "wheel_radius", wheel_radius);
  common::require_positive(context, "steps_per_revolution", steps_per_revolution);
  common::require_in_range(context, "max_steps_per_second", max_steps_per_second, 1, kFirmwareMaxSteps);
}

std::int16_t speed_to_steps(double wheel_speed, const EpuckConfig& config) {
  if (!std::isfinite(wheel_speed)) return 0;
  const double limit = config.max_steps_per_second;
  const double steps = std::clamp(wheel_speed / metres_per_step(config), -limit, limit);
  return static_cast<std::int16_t>(std::lround(steps));
}

double steps_to_speed(int steps_per_second, const EpuckConfig& config) {
  return steps_per_second * metres_per_step(config);
}

EpuckPacket encode(const EpuckCommand& command) {
  EpuckPacket bytes{};
  bytes[0] = kActuatorHeader;
  bytes[1] = command.request;
  bytes[2] = command.settings;
  put_int16(bytes, 3, command.left_steps);
  put_int16(bytes, 5, command.right_steps);
  bytes[7] = command.leds;
  std::copy(command.rgb.begin(), command.rgb.end(), bytes.begin() + 8);
  bytes[20] = command.sound;
  return bytes;
}

std::optional<EpuckCommand> decode(std::span<const std::uint8_t, kPacketSize> bytes) {
  if (bytes[0] != kActuatorHeader) return std::nullopt;
  EpuckCommand command;
  command.request = bytes[1];
  command.settings = bytes[2];
  command.left_steps = get_int16(bytes, 3);
  command.right_steps = get_int16(bytes, 5);
  command.leds = bytes[7];
  std::copy(bytes.begin() + 8, bytes.begin() + 20, command.rgb.begin());
  command.sound = bytes[20];
  return command;
}

}  // namespace mact::gateway
