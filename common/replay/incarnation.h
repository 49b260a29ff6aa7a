#pragma once
/// The incarnation of a transitions producer (TransitionChunk::incarnation)
/// from the wall clock, shared by the actor process and the gateway:
///
///   chunk.incarnation = clock_incarnation();  // once, when the process starts
///
/// A restarted producer gets a higher value, so the learner's buffer starts a
/// new sequence for it instead of refusing its episode ids as old.

#include <chrono>
#include <cstdint>

namespace mact::common {

/// Tenths of a second since 2026-01-01 00:00 UTC (restarts are slower than
/// that), at least 1; fits a uint32 until 2039.
inline std::uint32_t clock_incarnation() {
  constexpr std::int64_t k20260101 = 1767225600;  // seconds since the Unix epoch
  const auto tenths = std::chrono::duration_cast<std::chrono::milliseconds>(
                          std::chrono::system_clock::now().time_since_epoch())
                          .count() / 100 - k20260101 * 10;
  return static_cast<std::uint32_t>(tenths > 0 ? tenths : 1);
}

}  // namespace mact::common
