#pragma once
/// Replay buffer for continuous transitions (MACT, DESIGN.md "Learning").
///
/// Stores the steps of every (actor, agent, episode) sequence and samples
/// either single transitions (plain SAC) or consecutive pairs (T_t, T_{t+1})
/// of one agent in one episode with no gap, which mixup blends.
///
/// Layout: one flat ring of `capacity` records, struct-of-arrays, allocated
/// once at construction. A record is one observation plus, for a transition
/// record, the action, reward and terminal flag taken from it and a link to
/// the record holding its next observation. Inside a contiguous segment the
/// next observation of step t IS the observation of step t + 1, so every
/// observation is stored once; the only extra record per segment is its
/// "tail", the next observation of its last step. When the next chunk of a
/// segment arrives, the tail record becomes that chunk's first transition
/// (its observation is already there), so a segment fed chunk by chunk, or
/// step by step through add_step(), still costs one record per step plus one.
///
/// Segments: a new segment starts on a new episode, on a gap in the step
/// index (a lost chunk), when the continuation no longer matches the stored
/// tail (the tail was evicted, or obs[0] differs from it bit for bit), and for
/// a new (actor, agent). Links never cross a segment, so pairs never cross an
/// episode end, a lost step or two agents.
///
/// Eviction: FIFO by insertion of records. Links always point from an older
/// record to a newer one, so evicting the oldest record never leaves a
/// dangling link.
///
/// Sampling: sample() draws a live record uniformly and rejects tails (at
/// least about half the records are transitions, so ~2 draws expected);
/// sample_pairs() draws uniformly from a dense index of pair starts (O(1)
/// insert / swap-remove). Both are O(1) per sample and allocation-free once
/// the output batches have their size.
///
/// Hot storage per record (bytes_per_slot): obs 4*obs_dim, action 4*act_dim,
/// reward 4, next link 4, pair-index position 4, pair-index entry 4, flags 1,
/// i.e. 4*(obs_dim + act_dim) + 17 bytes; 245 bytes at the shipped obs_dim 55,
/// act_dim 2 (a buffer storing obs and next_obs separately needs 4*(2*obs_dim +
/// act_dim + 2) = 456). Cold metadata (per-sequence state, counters) lives apart.
///
/// Checkpoints: write() / read() save and restore the whole state, so that a
/// restored buffer samples and continues its sequences exactly as the original
/// would (format below, at write()).
///
/// Not thread-safe: one thread adds and samples (a DDS listener hands chunks
/// over to that thread).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "common/util/rng.h"
#include "common/replay/transition_batch.h"
#include "common/replay/transition_chunk.h"

namespace mact::common {

class BinaryReader;
class BinaryWriter;

/// Definition of a ContinuousTransitionBuffer; validate() throws
/// common::ConfigError naming the field.
struct ContinuousBufferConfig {
  /// Ring records (transitions plus one tail observation per segment);
  /// bounds memory to capacity * bytes_per_slot(). In [2, 2^31].
  std::int64_t capacity = 1'000'000;
  int obs_dim = 0;  ///< floats per observation, must be positive
  int act_dim = 0;  ///< floats per action, must be positive
  /// Most (actor, agent) sequences tracked for continuation. When full,
  /// sequences whose tail was evicted are forgotten; if still full, a new
  /// sequence is stored but not tracked (its next chunk starts a new segment).
  int max_sequences = 65536;

  void validate() const;
};

/// Outcome of add_chunk()/add_step(). Everything but kAccepted drops the whole
/// chunk and is counted in BufferCounters::dropped.
enum class ChunkStatus : std::uint8_t {
  kAccepted = 0,
  kBadDims,      ///< obs_dim / act_dim differ from the buffer's
  kBadSize,      ///< empty chunk, or array sizes inconsistent with steps and dims
  kNonFinite,    ///< NaN or Inf in obs, actions, rewards or next_obs_last
  kBadTerminal,  ///< a terminal flag not in {0, 1}, or terminal before the last step
  kOutOfOrder,   ///< older episode, overlapping steps, or steps after the episode ended
  kTooLarge,     ///< more steps than the ring can hold (steps + 1 > capacity)
};
inline constexpr int kNumChunkStatus = 7;

/// Monotonic counters since construction.
struct BufferCounters {
  std::uint64_t chunks_accepted = 0;
  std::uint64_t steps_accepted = 0;
  /// Dropped chunks by reason, indexed by ChunkStatus (entry 0 stays 0).
  std::array<std::uint64_t, kNumChunkStatus> dropped{};
  std::uint64_t steps_dropped = 0;
  std::uint64_t segments_started = 0;
  std::uint64_t gaps = 0;               ///< segments started because first_step skipped steps
  std::uint64_t continuity_breaks = 0;  ///< expected step, but tail evicted or obs[0] != tail
  std::uint64_t records_evicted = 0;
  std::uint64_t untracked_sequences = 0;
  /// Chunks that started a newer incarnation of a tracked (actor, agent).
  std::uint64_t new_incarnations = 0;

  std::uint64_t dropped_total() const;
};

class ContinuousTransitionBuffer {
 public:
  /// Allocates the whole ring (capacity * bytes_per_slot() bytes).
  /// Throws common::ConfigError if the config is invalid.
  explicit ContinuousTransitionBuffer(const ContinuousBufferConfig& config);

  /// Validates and stores a chunk of consecutive steps of one agent. Never
  /// throws or aborts on bad data: a bad chunk is dropped as a whole, counted,
  /// and its status returned. Per (actor_id, agent_id): the incarnation must
  /// not decrease (a higher one is a restarted actor: a new sequence whose
  /// episode ids start afresh); within an incarnation episode_id must not
  /// decrease; within an episode, first_step must not go back and no step may
  /// follow the episode's end (a terminal step or a truncated chunk).
  ChunkStatus add_chunk(const TransitionChunk& chunk);

  /// One step, for the in-process trainer; same checks and storage as a
  /// one-step chunk (obs must equal the previous step's next_obs for the
  /// segment to continue). obs and next_obs: obs_dim floats; action: act_dim.
  /// terminal: no bootstrap (implies the episode ends). episode_end: the
  /// episode ends after this step (terminal or time-out).
  ChunkStatus add_step(std::uint32_t actor_id, std::uint32_t agent_id, std::uint64_t episode_id,
                       std::uint32_t step, std::span<const float> obs,
                       std::span<const float> action, float reward, bool terminal,
                       std::span<const float> next_obs, bool episode_end);

  /// n transitions drawn uniformly (with replacement) from the stored ones
  /// into out (resized to n rows). Preconditions: n > 0, size() > 0.
  void sample(int n, common::Rng& rng, TransitionBatch& out) const;

  /// n consecutive pairs drawn uniformly (with replacement) from the stored
  /// ones: row k of t is T_t, row k of t1 is T_{t+1} of the same agent and
  /// episode, t.next_obs.row(k) == t1.obs.row(k), and T_t is not terminal.
  /// Preconditions: n > 0, num_pairs() > 0.
  void sample_pairs(int n, common::Rng& rng, TransitionBatch& t, TransitionBatch& t1) const;

  /// n transitions uniformly over ALL stored transitions into `t` (as
  /// sample()), and into `t1` each one's successor T_{t+1} in the same segment
  /// where it has one (it is not terminal and the next step is stored); where
  /// it has none, t1's row is a copy of t's row, so that any mixup of the two
  /// rows gives T_t exactly (the reference code's eps = 1 at episode ends).
  /// Unlike sample_pairs(), terminal transitions are sampled at their share.
  void sample_with_successor(int n, common::Rng& rng, TransitionBatch& t,
                             TransitionBatch& t1) const;

  std::int64_t size() const { return transitions_; }  ///< stored transitions
  std::int64_t num_pairs() const { return static_cast<std::int64_t>(pair_starts_.size()); }
  /// Segments with at least their tail record still stored.
  std::int64_t num_segments() const { return live_records() - transitions_; }
  std::int64_t capacity() const { return capacity_; }

  /// Hot bytes per ring record for the given dims (see the file comment).
  static std::size_t bytes_per_slot(int obs_dim, int act_dim);
  /// Hot bytes of the records holding data: live records * bytes_per_slot().
  std::size_t bytes_used() const;
  /// Hot bytes allocated: capacity * bytes_per_slot().
  std::size_t bytes_reserved() const;
  /// bytes_used() / size(): the cost of one stored transition including the
  /// segment tails (0 when empty).
  double bytes_per_transition() const;

  const BufferCounters& counters() const { return counters_; }
  const ContinuousBufferConfig& config() const { return config_; }

  /// Appends the whole state (config, ring contents of the live records, links, pair index,
  /// per-sequence continuation state, counters) to `writer`, checksummed. Cost: live records only
  /// (a buffer that has not wrapped writes only what it holds). Equal states give equal bytes.
  ///
  /// Format (version 1, little-endian), four sections, each closed by a u64 FNV-1a checksum
  /// (BinaryWriter::checksum()):
  ///   header:    char[8] "MACTBUF" + '\0', u32 version, i64 capacity, i32 obs_dim, i32 act_dim,
  ///              i32 max_sequences
  ///   state:     u64 records ever written (R), u64 pair count P, u64 sequence count S,
  ///              16 x u64 counters (BufferCounters in declaration order)
  ///   records:   the live records are ring slots [0, L), L = min(R, capacity) (slot = serial %
  ///              capacity; R and capacity restore the serials): f32 obs[L][obs_dim],
  ///              f32 action[L][act_dim], f32 reward[L], u32 next slot[L], u8 flags[L]
  ///              (1 transition, 2 terminal), then u32 pair-start slots[P] in index order
  ///   sequences: S x {u64 key (actor_id << 32 | agent_id), u32 incarnation, u64 episode_id,
  ///              u32 next_step, u8 open, u64 tail serial, u64 last serial}, keys increasing
  /// Size: 216 + L * (4 * (obs_dim + act_dim) + 9) + 4 P + 41 S bytes.
  void write(BinaryWriter& writer) const;
  /// Replaces this buffer's state with one written by write(). The stored capacity/obs_dim/
  /// act_dim/max_sequences must equal this buffer's config; otherwise, or on corruption/
  /// truncation/implausible values (links out of range, pair index inconsistent), throws
  /// ConfigError naming the field, and *this is unchanged (read into temporaries, then swap).
  /// Peak memory: a second ring (bytes_reserved()) while reading.
  void read(BinaryReader& reader);

 private:
  struct ChunkView {
    std::uint32_t actor_id;
    std::uint32_t incarnation;
    std::uint32_t agent_id;
    std::uint64_t episode_id;
    std::uint32_t first_step;
    int steps;
    const float* obs;
    const float* actions;
    const float* rewards;
    const std::uint8_t* terminals;
    bool truncated;
    const float* next_obs_last;
  };
  // Cold: continuation state of one (actor, agent).
  struct SequenceState {
    std::uint32_t incarnation = 0;
    std::uint64_t episode_id = 0;
    std::uint32_t next_step = 0;    // expected first_step of the next chunk
    bool open = false;              // episode not ended
    std::uint64_t tail_serial = 0;  // record holding next_obs of the last step
    std::uint64_t last_serial = 0;  // record of the last step (a transition)
  };

  ChunkStatus ingest(const ChunkView& chunk);
  ChunkStatus drop(ChunkStatus status, int steps);
  std::int64_t live_records() const;
  bool survives(std::uint64_t serial, std::uint64_t extra_writes) const;
  std::uint32_t slot_of(std::uint64_t serial) const;
  std::uint32_t append_record(const float* obs);
  void set_transition(std::uint32_t slot, const float* action, float reward, bool terminal,
                      std::uint32_t next_slot);
  void add_pair_start(std::uint32_t slot);
  void remove_pair_start(std::uint32_t slot);
  void fill_row(TransitionBatch& out, int row, std::uint32_t slot) const;
  std::uint32_t random_transition_slot(common::Rng& rng) const;  // live records > 0
  SequenceState* track_new(std::uint64_t key);  // nullptr when full
  // read(): checks the records just read and rebuilds transitions_ and pair_pos_.
  void check_loaded_records(const BinaryReader& reader);
  // read(): checks one sequence just read against the loaded records.
  void check_loaded_sequence(const BinaryReader& reader, const SequenceState& state) const;

  ContinuousBufferConfig config_;
  std::int64_t capacity_;
  std::size_t obs_dim_;
  std::size_t act_dim_;

  // Hot, one entry per ring record (slot = serial % capacity).
  std::vector<float> obs_;              // capacity x obs_dim
  std::vector<float> action_;           // capacity x act_dim
  std::vector<float> reward_;           // capacity
  std::vector<std::uint32_t> next_;     // slot holding the next observation
  std::vector<std::uint32_t> pair_pos_; // position in pair_starts_, or kNoPair
  std::vector<std::uint8_t> flags_;     // kTransitionBit | kTerminalBit
  std::vector<std::uint32_t> pair_starts_;  // dense index of pair-start slots
  std::uint64_t next_serial_ = 0;       // records ever written
  std::int64_t transitions_ = 0;

  // Cold.
  std::unordered_map<std::uint64_t, SequenceState> sequences_;
  BufferCounters counters_;
};

}  // namespace mact::common
