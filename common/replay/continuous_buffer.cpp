#include "common/replay/continuous_buffer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "common/check.h"
#include "common/nn/serialization.h"
#include "common/util/config_error.h"

namespace mact::common {

namespace {

constexpr std::uint32_t kNoPair = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint8_t kTransitionBit = 1;
constexpr std::uint8_t kTerminalBit = 2;
// Slots are uint32 and kNoPair must stay out of range.
constexpr std::int64_t kMaxCapacity = std::int64_t{1} << 31;
// Rejection draws before sample() falls back to a scan (never reached in
// practice: at least about half the records are transitions).
constexpr int kMaxRejections = 64;

constexpr char kCheckpointMagic[8] = {'M', 'A', 'C', 'T', 'B', 'U', 'F', '\0'};
constexpr std::uint32_t kCheckpointVersion = 1;
// Records ever written, as read from a checkpoint: far beyond any run (4e18),
// and keeps the serial arithmetic of survives() from overflowing.
constexpr std::uint64_t kMaxSerial = std::uint64_t{1} << 62;

bool all_finite(const float* values, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

std::uint64_t sequence_key(std::uint32_t actor_id, std::uint32_t agent_id) {
  return (std::uint64_t{actor_id} << 32) | agent_id;
}

// Every counter in declaration order (the checkpoint's order); Counters is
// BufferCounters or const BufferCounters.
template <typename Counters, typename Visit>
void visit_counters(Counters& counters, Visit&& visit) {
  visit(counters.chunks_accepted);
  visit(counters.steps_accepted);
  for (auto& count : counters.dropped) visit(count);
  visit(counters.steps_dropped);
  visit(counters.segments_started);
  visit(counters.gaps);
  visit(counters.continuity_breaks);
  visit(counters.records_evicted);
  visit(counters.untracked_sequences);
  visit(counters.new_incarnations);
}

}  // namespace

void ContinuousBufferConfig::validate() const {
  const std::string context = "continuous_buffer";
  common::require_in_range(context, "capacity", static_cast<double>(capacity), 2.0,
                           static_cast<double>(kMaxCapacity));
  common::require_positive(context, "obs_dim", obs_dim);
  common::require_positive(context, "act_dim", act_dim);
  common::require_positive(context, "max_sequences", max_sequences);
}

std::uint64_t BufferCounters::dropped_total() const {
  std::uint64_t total = 0;
  for (std::uint64_t count : dropped) total += count;
  return total;
}

ContinuousTransitionBuffer::ContinuousTransitionBuffer(const ContinuousBufferConfig& config)
    : config_(config) {
  config_.validate();
  capacity_ = config_.capacity;
  obs_dim_ = static_cast<std::size_t>(config_.obs_dim);
  act_dim_ = static_cast<std::size_t>(config_.act_dim);
  const auto cap = static_cast<std::size_t>(capacity_);
  obs_.assign(cap * obs_dim_, 0.0f);
  action_.assign(cap * act_dim_, 0.0f);
  reward_.assign(cap, 0.0f);
  next_.assign(cap, 0);
  pair_pos_.assign(cap, kNoPair);
  flags_.assign(cap, 0);
  pair_starts_.reserve(cap);
  sequences_.reserve(std::min<std::size_t>(static_cast<std::size_t>(config_.max_sequences), 4096));
}

std::size_t ContinuousTransitionBuffer::bytes_per_slot(int obs_dim, int act_dim) {
  const auto floats = static_cast<std::size_t>(obs_dim + act_dim + 1);  // obs, action, reward
  return floats * sizeof(float) + sizeof(std::uint32_t) * 3 + sizeof(std::uint8_t);
}

std::int64_t ContinuousTransitionBuffer::live_records() const {
  return static_cast<std::int64_t>(
      std::min<std::uint64_t>(next_serial_, static_cast<std::uint64_t>(capacity_)));
}

std::size_t ContinuousTransitionBuffer::bytes_used() const {
  return static_cast<std::size_t>(live_records()) *
         bytes_per_slot(config_.obs_dim, config_.act_dim);
}

std::size_t ContinuousTransitionBuffer::bytes_reserved() const {
  return static_cast<std::size_t>(capacity_) * bytes_per_slot(config_.obs_dim, config_.act_dim);
}

double ContinuousTransitionBuffer::bytes_per_transition() const {
  if (transitions_ == 0) return 0.0;
  return static_cast<double>(bytes_used()) / static_cast<double>(transitions_);
}

bool ContinuousTransitionBuffer::survives(std::uint64_t serial, std::uint64_t extra_writes) const {
  return serial < next_serial_ &&
         next_serial_ + extra_writes - serial <= static_cast<std::uint64_t>(capacity_);
}

std::uint32_t ContinuousTransitionBuffer::slot_of(std::uint64_t serial) const {
  return static_cast<std::uint32_t>(serial % static_cast<std::uint64_t>(capacity_));
}

std::uint32_t ContinuousTransitionBuffer::append_record(const float* obs) {
  const std::uint32_t slot = slot_of(next_serial_);
  if (next_serial_ >= static_cast<std::uint64_t>(capacity_)) {
    // FIFO: the slot holds the oldest record. Every link into it comes from an
    // even older record, already evicted.
    if (flags_[slot] & kTransitionBit) --transitions_;
    if (pair_pos_[slot] != kNoPair) remove_pair_start(slot);
    ++counters_.records_evicted;
  }
  std::memcpy(&obs_[slot * obs_dim_], obs, obs_dim_ * sizeof(float));
  flags_[slot] = 0;  // a tail until set_transition()
  ++next_serial_;
  return slot;
}

void ContinuousTransitionBuffer::set_transition(std::uint32_t slot, const float* action,
                                                float reward, bool terminal,
                                                std::uint32_t next_slot) {
  MACT_CHECK(!(flags_[slot] & kTransitionBit)) << "slot " << slot << " is already a transition";
  std::memcpy(&action_[slot * act_dim_], action, act_dim_ * sizeof(float));
  reward_[slot] = reward;
  next_[slot] = next_slot;
  flags_[slot] = static_cast<std::uint8_t>(kTransitionBit | (terminal ? kTerminalBit : 0));
  ++transitions_;
}

void ContinuousTransitionBuffer::add_pair_start(std::uint32_t slot) {
  MACT_CHECK(pair_pos_[slot] == kNoPair) << "slot " << slot << " already starts a pair";
  pair_pos_[slot] = static_cast<std::uint32_t>(pair_starts_.size());
  pair_starts_.push_back(slot);  // capacity reserved: no allocation
}

void ContinuousTransitionBuffer::remove_pair_start(std::uint32_t slot) {
  const std::uint32_t pos = pair_pos_[slot];
  const std::uint32_t moved = pair_starts_.back();
  pair_starts_[pos] = moved;
  pair_pos_[moved] = pos;
  pair_starts_.pop_back();
  pair_pos_[slot] = kNoPair;
}

ChunkStatus ContinuousTransitionBuffer::drop(ChunkStatus status, int steps) {
  ++counters_.dropped[static_cast<std::size_t>(status)];
  counters_.steps_dropped += static_cast<std::uint64_t>(std::max(steps, 0));
  return status;
}

ChunkStatus ContinuousTransitionBuffer::add_chunk(const TransitionChunk& chunk) {
  const int steps = chunk.steps();
  if (chunk.obs_dim != config_.obs_dim || chunk.act_dim != config_.act_dim) {
    return drop(ChunkStatus::kBadDims, steps);
  }
  const auto n = static_cast<std::size_t>(steps);
  if (steps <= 0 || chunk.obs.size() != n * obs_dim_ || chunk.actions.size() != n * act_dim_ ||
      chunk.terminals.size() != n || chunk.next_obs_last.size() != obs_dim_) {
    return drop(ChunkStatus::kBadSize, steps);
  }
  const ChunkView view{chunk.actor_id,       chunk.incarnation,    chunk.agent_id,       chunk.episode_id,
                       chunk.first_step,     steps,                chunk.obs.data(),
                       chunk.actions.data(), chunk.rewards.data(), chunk.terminals.data(),
                       chunk.truncated,      chunk.next_obs_last.data()};
  return ingest(view);
}

ChunkStatus ContinuousTransitionBuffer::add_step(std::uint32_t actor_id, std::uint32_t agent_id,
                                                 std::uint64_t episode_id, std::uint32_t step,
                                                 std::span<const float> obs,
                                                 std::span<const float> action, float reward,
                                                 bool terminal, std::span<const float> next_obs,
                                                 bool episode_end) {
  if (obs.size() != obs_dim_ || next_obs.size() != obs_dim_ || action.size() != act_dim_) {
    return drop(ChunkStatus::kBadSize, 1);
  }
  const std::uint8_t terminal_flag = terminal ? 1 : 0;
  const ChunkView view{actor_id,       0,             agent_id,      episode_id,
                       step,           1,             obs.data(),
                       action.data(),  &reward,       &terminal_flag,
                       episode_end && !terminal,      next_obs.data()};
  return ingest(view);
}

ContinuousTransitionBuffer::SequenceState* ContinuousTransitionBuffer::track_new(
    std::uint64_t key) {
  if (sequences_.size() >= static_cast<std::size_t>(config_.max_sequences)) {
    // Forget sequences that can no longer continue (their tail is gone).
    std::erase_if(sequences_, [this](const auto& entry) {
      return !survives(entry.second.tail_serial, 0);
    });
    if (sequences_.size() >= static_cast<std::size_t>(config_.max_sequences)) {
      ++counters_.untracked_sequences;
      return nullptr;
    }
  }
  return &sequences_.emplace(key, SequenceState{}).first->second;
}

ChunkStatus ContinuousTransitionBuffer::ingest(const ChunkView& chunk) {
  const int steps = chunk.steps;
  const auto n = static_cast<std::size_t>(steps);

  // ---- validate everything before touching the ring -------------------------
  if (steps <= 0) return drop(ChunkStatus::kBadSize, steps);
  if (static_cast<std::uint64_t>(chunk.first_step) + n >
      std::numeric_limits<std::uint32_t>::max()) {
    return drop(ChunkStatus::kBadSize, steps);
  }
  if (static_cast<std::int64_t>(n) + 1 > capacity_) return drop(ChunkStatus::kTooLarge, steps);
  if (!all_finite(chunk.obs, n * obs_dim_) || !all_finite(chunk.actions, n * act_dim_) ||
      !all_finite(chunk.rewards, n) || !all_finite(chunk.next_obs_last, obs_dim_)) {
    return drop(ChunkStatus::kNonFinite, steps);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint8_t flag = chunk.terminals[k];
    if (flag > 1 || (flag == 1 && k + 1 != n)) return drop(ChunkStatus::kBadTerminal, steps);
  }

  const std::uint64_t key = sequence_key(chunk.actor_id, chunk.agent_id);
  bool continues = false;
  auto it = sequences_.find(key);
  if (it != sequences_.end()) {
    const SequenceState& state = it->second;
    if (chunk.incarnation < state.incarnation) return drop(ChunkStatus::kOutOfOrder, steps);
    if (chunk.incarnation > state.incarnation) {
      // The actor restarted: its episode ids start again, nothing continues.
      ++counters_.new_incarnations;
    } else if (chunk.episode_id < state.episode_id) {
      return drop(ChunkStatus::kOutOfOrder, steps);
    } else if (chunk.episode_id == state.episode_id) {
      if (!state.open || chunk.first_step < state.next_step) {
        return drop(ChunkStatus::kOutOfOrder, steps);
      }
      if (chunk.first_step > state.next_step) {
        ++counters_.gaps;
      } else if (survives(state.tail_serial, n) &&
                 std::memcmp(&obs_[slot_of(state.tail_serial) * obs_dim_], chunk.obs,
                             obs_dim_ * sizeof(float)) == 0) {
        continues = true;
      } else {
        ++counters_.continuity_breaks;
      }
    }
  }

  // ---- store ---------------------------------------------------------------
  SequenceState* state = it != sequences_.end() ? &it->second : track_new(key);

  // Steps stored in new records: all of them, or all but step 0 whose
  // observation is already the old tail record.
  const std::size_t first_new = continues ? 1 : 0;
  const std::uint64_t first_serial = next_serial_;
  for (std::size_t k = first_new; k < n; ++k) append_record(chunk.obs + k * obs_dim_);
  const std::uint64_t tail_serial = next_serial_;
  append_record(chunk.next_obs_last);

  // Step k lives at record serial_of_step(k); its next observation at k + 1.
  auto serial_of_step = [&](std::size_t k) {
    return continues && k == 0 ? state->tail_serial : first_serial + (k - first_new);
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t slot = slot_of(serial_of_step(k));
    const std::uint32_t next_slot = slot_of(k + 1 < n ? serial_of_step(k + 1) : tail_serial);
    set_transition(slot, chunk.actions + k * act_dim_, chunk.rewards[k], chunk.terminals[k] == 1,
                   next_slot);
  }
  // Pair starts: every step whose successor is a transition of the same
  // segment; only the last step can be terminal, and it has no successor yet.
  if (continues && survives(state->last_serial, 0)) add_pair_start(slot_of(state->last_serial));
  for (std::size_t k = 0; k + 1 < n; ++k) add_pair_start(slot_of(serial_of_step(k)));

  if (!continues) ++counters_.segments_started;
  ++counters_.chunks_accepted;
  counters_.steps_accepted += n;

  if (state != nullptr) {
    const std::uint64_t last_serial = serial_of_step(n - 1);  // reads the old tail_serial
    state->incarnation = chunk.incarnation;
    state->episode_id = chunk.episode_id;
    state->next_step = chunk.first_step + static_cast<std::uint32_t>(n);
    state->open = chunk.terminals[n - 1] == 0 && !chunk.truncated;
    state->tail_serial = tail_serial;
    state->last_serial = last_serial;
  }
  return ChunkStatus::kAccepted;
}

void ContinuousTransitionBuffer::fill_row(TransitionBatch& out, int row, std::uint32_t slot) const {
  const auto r = static_cast<std::size_t>(row);
  std::memcpy(out.obs.data() + r * obs_dim_, &obs_[slot * obs_dim_], obs_dim_ * sizeof(float));
  std::memcpy(out.action.data() + r * act_dim_, &action_[slot * act_dim_],
              act_dim_ * sizeof(float));
  out.reward[row] = reward_[slot];
  std::memcpy(out.next_obs.data() + r * obs_dim_, &obs_[next_[slot] * obs_dim_],
              obs_dim_ * sizeof(float));
  out.terminal[row] = (flags_[slot] & kTerminalBit) ? 1.0f : 0.0f;
}

std::uint32_t ContinuousTransitionBuffer::random_transition_slot(common::Rng& rng) const {
  const auto live = static_cast<std::uint64_t>(live_records());
  const std::uint64_t oldest = next_serial_ - live;
  std::uniform_int_distribution<std::uint64_t> pick(0, live - 1);
  std::uint64_t serial = oldest + pick(rng);
  int tries = 1;
  while (!(flags_[slot_of(serial)] & kTransitionBit) && tries < kMaxRejections) {
    serial = oldest + pick(rng);
    ++tries;
  }
  // Fallback keeps the loop bounded: the next transition after the last draw.
  while (!(flags_[slot_of(serial)] & kTransitionBit)) {
    serial = serial + 1 < next_serial_ ? serial + 1 : oldest;
  }
  return slot_of(serial);
}

void ContinuousTransitionBuffer::sample(int n, common::Rng& rng, TransitionBatch& out) const {
  MACT_CHECK(n > 0) << "n = " << n;
  MACT_CHECK(transitions_ > 0) << "sample() from an empty buffer";
  out.resize(n, config_.obs_dim, config_.act_dim);
  for (int row = 0; row < n; ++row) fill_row(out, row, random_transition_slot(rng));
}

void ContinuousTransitionBuffer::sample_pairs(int n, common::Rng& rng, TransitionBatch& t,
                                              TransitionBatch& t1) const {
  MACT_CHECK(n > 0) << "n = " << n;
  MACT_CHECK(!pair_starts_.empty()) << "sample_pairs() with no stored pair";
  t.resize(n, config_.obs_dim, config_.act_dim);
  t1.resize(n, config_.obs_dim, config_.act_dim);
  std::uniform_int_distribution<std::size_t> pick(0, pair_starts_.size() - 1);
  for (int row = 0; row < n; ++row) {
    const std::uint32_t slot = pair_starts_[pick(rng)];
    fill_row(t, row, slot);
    fill_row(t1, row, next_[slot]);
  }
}

void ContinuousTransitionBuffer::sample_with_successor(int n, common::Rng& rng, TransitionBatch& t,
                                                       TransitionBatch& t1) const {
  MACT_CHECK(n > 0) << "n = " << n;
  MACT_CHECK(transitions_ > 0) << "sample_with_successor() from an empty buffer";
  t.resize(n, config_.obs_dim, config_.act_dim);
  t1.resize(n, config_.obs_dim, config_.act_dim);
  for (int row = 0; row < n; ++row) {
    const std::uint32_t slot = random_transition_slot(rng);
    fill_row(t, row, slot);
    // A pair start is exactly "non-terminal with a stored successor in the segment".
    fill_row(t1, row, pair_pos_[slot] != kNoPair ? next_[slot] : slot);
  }
}

void ContinuousTransitionBuffer::write(BinaryWriter& writer) const {
  write_magic_and_version(writer, kCheckpointMagic, kCheckpointVersion);
  writer.i64(capacity_);
  writer.i32(config_.obs_dim);
  writer.i32(config_.act_dim);
  writer.i32(config_.max_sequences);
  writer.checksum();

  writer.u64(next_serial_);
  writer.u64(pair_starts_.size());
  writer.u64(sequences_.size());
  visit_counters(counters_, [&](std::uint64_t value) { writer.u64(value); });
  writer.checksum();

  // The live records always occupy slots [0, live): all of them once the ring
  // has wrapped, the first `live` before. Slot order, not serial order: the
  // reader restores next_serial_ and capacity, hence every record's slot.
  const auto live = static_cast<std::size_t>(live_records());
  writer.bytes(obs_.data(), live * obs_dim_ * sizeof(float));
  writer.bytes(action_.data(), live * act_dim_ * sizeof(float));
  writer.bytes(reward_.data(), live * sizeof(float));
  writer.bytes(next_.data(), live * sizeof(std::uint32_t));
  writer.bytes(flags_.data(), live * sizeof(std::uint8_t));
  writer.bytes(pair_starts_.data(), pair_starts_.size() * sizeof(std::uint32_t));
  writer.checksum();

  // By key: unordered_map iteration order would make equal states write different bytes.
  std::vector<std::uint64_t> keys;
  keys.reserve(sequences_.size());
  for (const auto& entry : sequences_) keys.push_back(entry.first);
  std::sort(keys.begin(), keys.end());
  for (const std::uint64_t key : keys) {
    const SequenceState& state = sequences_.at(key);
    writer.u64(key);
    writer.u32(state.incarnation);
    writer.u64(state.episode_id);
    writer.u32(state.next_step);
    const std::uint8_t open = state.open ? 1 : 0;
    writer.bytes(&open, sizeof open);
    writer.u64(state.tail_serial);
    writer.u64(state.last_serial);
  }
  writer.checksum();
}

void ContinuousTransitionBuffer::read(BinaryReader& reader) {
  read_magic_and_version(reader, kCheckpointMagic, kCheckpointVersion,
                         "not a continuous replay buffer checkpoint");
  const std::int64_t capacity = reader.i64("capacity");
  const std::int32_t obs_dim = reader.i32("obs_dim");
  const std::int32_t act_dim = reader.i32("act_dim");
  const std::int32_t max_sequences = reader.i32("max_sequences");
  reader.checksum("header_checksum");
  auto expect_config = [&](const char* field, std::int64_t stored, std::int64_t own) {
    if (stored != own) {
      reader.fail(field, std::to_string(stored) + ", this buffer has " + std::to_string(own));
    }
  };
  expect_config("capacity", capacity, capacity_);
  expect_config("obs_dim", obs_dim, config_.obs_dim);
  expect_config("act_dim", act_dim, config_.act_dim);
  expect_config("max_sequences", max_sequences, config_.max_sequences);

  // Everything goes into `loaded`; *this changes only in the final move.
  ContinuousTransitionBuffer loaded(config_);
  loaded.next_serial_ = reader.u64("records_written");
  const std::uint64_t num_pairs = reader.u64("num_pairs");
  const std::uint64_t num_sequences = reader.u64("num_sequences");
  visit_counters(loaded.counters_, [&](std::uint64_t& value) { value = reader.u64("counters"); });
  reader.checksum("state_checksum");
  if (loaded.next_serial_ > kMaxSerial) {
    reader.fail("records_written", "implausible value " + std::to_string(loaded.next_serial_));
  }
  const auto live = static_cast<std::uint64_t>(loaded.live_records());
  if (num_pairs > live) {
    reader.fail("num_pairs", std::to_string(num_pairs) + " pairs in " + std::to_string(live) +
                                 " records");
  }
  if (num_sequences > static_cast<std::uint64_t>(config_.max_sequences)) {
    reader.fail("num_sequences", std::to_string(num_sequences) + " > max_sequences " +
                                     std::to_string(config_.max_sequences));
  }
  if (loaded.counters_.dropped[static_cast<std::size_t>(ChunkStatus::kAccepted)] != 0) {
    reader.fail("counters", "accepted chunks counted as dropped");
  }
  if (loaded.counters_.records_evicted != loaded.next_serial_ - live) {
    reader.fail("counters", "records_evicted " + std::to_string(loaded.counters_.records_evicted) +
                                " != records written - live records " +
                                std::to_string(loaded.next_serial_ - live));
  }

  const auto n = static_cast<std::size_t>(live);
  reader.bytes(loaded.obs_.data(), n * obs_dim_ * sizeof(float), "obs");
  reader.bytes(loaded.action_.data(), n * act_dim_ * sizeof(float), "action");
  reader.bytes(loaded.reward_.data(), n * sizeof(float), "reward");
  reader.bytes(loaded.next_.data(), n * sizeof(std::uint32_t), "next");
  reader.bytes(loaded.flags_.data(), n * sizeof(std::uint8_t), "flags");
  loaded.pair_starts_.resize(static_cast<std::size_t>(num_pairs));  // within the reserved capacity
  reader.bytes(loaded.pair_starts_.data(), loaded.pair_starts_.size() * sizeof(std::uint32_t),
               "pair_starts");
  reader.checksum("records_checksum");
  loaded.check_loaded_records(reader);

  struct StoredSequence {
    std::uint64_t key = 0;
    std::uint8_t open = 0;
    SequenceState state;
  };
  std::vector<StoredSequence> sequences(static_cast<std::size_t>(num_sequences));
  for (StoredSequence& stored : sequences) {
    stored.key = reader.u64("sequences.key");
    stored.state.incarnation = reader.u32("sequences.incarnation");
    stored.state.episode_id = reader.u64("sequences.episode_id");
    stored.state.next_step = reader.u32("sequences.next_step");
    reader.bytes(&stored.open, sizeof stored.open, "sequences.open");
    stored.state.open = stored.open == 1;
    stored.state.tail_serial = reader.u64("sequences.tail_serial");
    stored.state.last_serial = reader.u64("sequences.last_serial");
  }
  reader.checksum("sequences_checksum");
  std::vector<std::uint64_t> live_tails;
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const std::uint64_t key = sequences[i].key;
    const SequenceState& state = sequences[i].state;
    if (i > 0 && key <= sequences[i - 1].key) {
      reader.fail("sequences.key", "not strictly increasing at sequence " + std::to_string(i));
    }
    if (sequences[i].open > 1) {
      reader.fail("sequences.open", "invalid value " + std::to_string(sequences[i].open));
    }
    loaded.check_loaded_sequence(reader, state);
    if (loaded.survives(state.tail_serial, 0)) live_tails.push_back(state.tail_serial);
    loaded.sequences_.emplace(key, state);
  }
  // Two sequences continuing from one tail would both turn it into a transition.
  std::sort(live_tails.begin(), live_tails.end());
  if (std::adjacent_find(live_tails.begin(), live_tails.end()) != live_tails.end()) {
    reader.fail("sequences.tail_serial", "two sequences share a tail record");
  }

  *this = std::move(loaded);
}

void ContinuousTransitionBuffer::check_loaded_records(const BinaryReader& reader) {
  const auto live = static_cast<std::size_t>(live_records());
  if (!all_finite(obs_.data(), live * obs_dim_)) reader.fail("obs", "contains non-finite values");
  if (!all_finite(action_.data(), live * act_dim_)) {
    reader.fail("action", "contains non-finite values");
  }
  if (!all_finite(reward_.data(), live)) reader.fail("reward", "contains non-finite values");

  // Serial of a live slot: the one in [oldest, next_serial_) with that slot.
  const auto cap = static_cast<std::uint64_t>(capacity_);
  const std::uint64_t oldest = next_serial_ - live;
  auto serial_of_slot = [&](std::uint32_t slot) {
    return oldest + (slot + cap - oldest % cap) % cap;
  };
  transitions_ = 0;
  for (std::size_t s = 0; s < live; ++s) {
    const auto slot = static_cast<std::uint32_t>(s);
    const std::uint8_t flags = flags_[slot];
    if (flags != 0 && flags != kTransitionBit && flags != (kTransitionBit | kTerminalBit)) {
      reader.fail("flags", "slot " + std::to_string(slot) + ": invalid value " +
                               std::to_string(flags));
    }
    // Tails keep the link of an evicted record, or 0: in range, never followed.
    const std::uint32_t next = next_[slot];
    if (next >= live) {
      reader.fail("next", "slot " + std::to_string(slot) + " links to slot " +
                              std::to_string(next) + ", not a stored record");
    }
    if (!(flags & kTransitionBit)) continue;
    ++transitions_;
    // FIFO eviction relies on links pointing from older to newer records.
    if (serial_of_slot(next) <= serial_of_slot(slot)) {
      reader.fail("next", "slot " + std::to_string(slot) + " links back to slot " +
                              std::to_string(next));
    }
  }

  auto starts_pair = [&](std::uint32_t slot) {
    return flags_[slot] == kTransitionBit && (flags_[next_[slot]] & kTransitionBit) != 0;
  };
  for (std::size_t pos = 0; pos < pair_starts_.size(); ++pos) {
    const std::uint32_t slot = pair_starts_[pos];
    if (slot >= live) {
      reader.fail("pair_starts", "entry " + std::to_string(pos) + ": slot " +
                                     std::to_string(slot) + " is not a stored record");
    }
    if (pair_pos_[slot] != kNoPair) {
      reader.fail("pair_starts", "slot " + std::to_string(slot) + " listed twice");
    }
    if (!starts_pair(slot)) {
      reader.fail("pair_starts", "slot " + std::to_string(slot) +
                                     " is not a non-terminal transition with a stored successor");
    }
    pair_pos_[slot] = static_cast<std::uint32_t>(pos);
  }
  // Every such transition starts a pair (ingest() indexes each one), so the
  // index must hold all of them.
  std::size_t pair_starts = 0;
  for (std::size_t s = 0; s < live; ++s) {
    if (starts_pair(static_cast<std::uint32_t>(s))) ++pair_starts;
  }
  if (pair_starts != pair_starts_.size()) {
    reader.fail("pair_starts", std::to_string(pair_starts_.size()) + " entries, but " +
                                   std::to_string(pair_starts) + " stored pairs");
  }
}

void ContinuousTransitionBuffer::check_loaded_sequence(const BinaryReader& reader,
                                                       const SequenceState& state) const {
  // ingest() sets every tracked state from an accepted chunk: at least one
  // step, then its tail, both written.
  if (state.next_step == 0) reader.fail("sequences.next_step", "0 (no step stored)");
  if (state.tail_serial >= next_serial_) {
    reader.fail("sequences.tail_serial", std::to_string(state.tail_serial) +
                                             " not written yet (records written " +
                                             std::to_string(next_serial_) + ")");
  }
  if (state.last_serial >= state.tail_serial) {
    reader.fail("sequences.last_serial", std::to_string(state.last_serial) +
                                             " not before its tail " +
                                             std::to_string(state.tail_serial));
  }
  // Continuing turns the tail into a transition and the last step into a pair start.
  if (survives(state.tail_serial, 0) && flags_[slot_of(state.tail_serial)] != 0) {
    reader.fail("sequences.tail_serial",
                std::to_string(state.tail_serial) + " is a transition, not a tail");
  }
  if (survives(state.last_serial, 0)) {
    const std::uint32_t last = slot_of(state.last_serial);
    if (!(flags_[last] & kTransitionBit) || next_[last] != slot_of(state.tail_serial)) {
      reader.fail("sequences.last_serial", std::to_string(state.last_serial) +
                                               " is not the transition into its tail");
    }
    if (state.open && (flags_[last] & kTerminalBit)) {
      reader.fail("sequences.open", "episode open after a terminal step");
    }
  }
}

}  // namespace mact::common
