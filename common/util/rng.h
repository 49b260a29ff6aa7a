#pragma once
/// The one random engine type. Seeded explicitly and passed by reference;
/// there is no global randomness anywhere in MACT.

#include <cstdint>
#include <random>

namespace mact::common {

using Rng = std::mt19937_64;

/// Derives an independent seed for a sub-stream (e.g. arena k of actor a) from
/// a base seed, so that streams do not overlap (splitmix64 finaliser).
inline std::uint64_t derive_seed(std::uint64_t base, std::uint64_t stream) {
  std::uint64_t z = base + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace mact::common
