#pragma once
/// Conversions between the generated IDL types (idl/*.idl) and the core's
/// plain structs: the one place where wire data becomes core data. Include it
/// only in a process's DDS adapter (a service .cpp), never in a core header.
///
/// Wire data is untrusted: every decode checks the uint32 dims against
/// bounds, the array sizes against the dims, and reports why it refused.
/// Finiteness and sequence order are checked by the consumer (the buffer).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "common/nn/gaussian_policy.h"
#include "common/replay/transition_chunk.h"
#include "idl/beta.h"
#include "idl/episode.h"
#include "idl/policy.h"
#include "idl/transitions.h"

namespace mact::common::dds {

/// Bounds on what a chunk may claim (a hostile dim cannot make us allocate).
inline constexpr std::uint32_t kMaxWireObsDim = 4096;
inline constexpr std::uint32_t kMaxWireActDim = 64;
inline constexpr std::uint32_t kMaxWireChunkSteps = 100000;
/// Chunks per mact/transitions sample (a TransitionBatch); larger is refused.
inline constexpr std::size_t kMaxWireBatchChunks = 1024;

enum class DecodeStatus : std::uint8_t { kOk = 0, kBadDims, kBadSize };

/// Fills `out` from a core chunk (reuses out's storage).
void to_msg(const TransitionChunk& chunk, mact::msg::TransitionChunk& out);
/// Fills `out` from a wire chunk after checking dims (1..kMaxWire*) and that
/// every array has the size the dims and the step count imply.
DecodeStatus from_msg(const mact::msg::TransitionChunk& msg, TransitionChunk& out);

/// What decoding a mact/transitions sample gave: chunks appended, chunks refused by reason.
struct BatchDecode {
  std::size_t accepted = 0;
  std::size_t bad_dims = 0;
  std::size_t bad_size = 0;  ///< includes a whole batch refused (empty, or over kMaxWireBatchChunks: counted as 1 / as its size)
};
/// Appends every decodable chunk of a batch sample to `out` (a container of
/// TransitionChunk with emplace_back/pop_back) and counts the others. An
/// empty batch or one of more than kMaxWireBatchChunks chunks is refused whole.
template <class Chunks>
BatchDecode from_msg(const mact::msg::TransitionBatch& msg, Chunks& out) {
  BatchDecode result;
  const std::size_t n = msg.chunks().size();
  if (n == 0 || n > kMaxWireBatchChunks) {
    result.bad_size = n == 0 ? 1 : n;
    return result;
  }
  for (const mact::msg::TransitionChunk& wire : msg.chunks()) {
    const DecodeStatus status = from_msg(wire, out.emplace_back());
    if (status == DecodeStatus::kOk) {
      ++result.accepted;
    } else {
      out.pop_back();
      ++(status == DecodeStatus::kBadDims ? result.bad_dims : result.bad_size);
    }
  }
  return result;
}

/// A policy sample: the actor network's layer sizes and parameters.
void to_msg(const GaussianPolicy& policy, std::uint64_t version, std::uint64_t training_step,
            mact::msg::Policy& out);
/// The network of a policy sample, or nullopt with the reason in `why`: an
/// obs-spec hash other than `expected_obs_spec_hash`, implausible layer sizes
/// (2..16 layers of 1..4096, output even), a parameter count that does not
/// match them, or non-finite parameters.
std::optional<GaussianPolicy> from_msg(const mact::msg::Policy& msg, std::uint64_t expected_obs_spec_hash,
                                       std::string& why);

/// Nanoseconds since the Unix epoch (system clock), for stamp_ns fields.
std::int64_t now_ns();

}  // namespace mact::common::dds
