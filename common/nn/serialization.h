#pragma once
/// Binary files for networks and checkpoints.
///
/// An Mlp record (little-endian, x86-64 layout):
///   char[8]  magic "MACTMLP" + '\0'
///   u32      format version (kMlpFormatVersion)
///   u32      role (NetworkRole: what the network is for)
///   u64      obs-spec hash (identifies the observation layout it was trained on)
///   u32      number of layer sizes L+1, then i32 sizes[L+1]
///   u64      number of parameters n, then f32 parameters[n] (Mlp::parameters())
///   u64      FNV-1a 64 checksum of every byte above
/// Loading validates each field and throws ConfigError naming the file and the
/// field on a mismatch (wrong magic/version/role/hash, implausible or unexpected
/// sizes, non-finite values, bad checksum, truncation, trailing bytes).

#include <cstdint>
#include <istream>
#include <ostream>
#include <span>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "common/nn/mlp.h"
#include "common/nn/optimizer.h"

namespace mact::common {

inline constexpr std::uint32_t kMlpFormatVersion = 1;

/// What a stored network is for; a file of one role is refused as another.
enum class NetworkRole : std::uint32_t {
  kGeneric = 0,
  kGaussianPolicy = 1,
  kQCritic = 2,
  kDiscriminator = 3,
};

/// How a BinaryWriter / BinaryReader checksums its bytes.
enum class ChecksumKind {
  /// FNV-1a 64 over every byte: every format but the learner's checkpoint.
  kBytes,
  /// FNV-1a 64 over each bytes() call's 8-byte words (their remainder byte by
  /// byte): the same check of truncation and flipped bits with one multiply
  /// per 8 bytes instead of per byte (the byte loop is a chain of
  /// multiplies: ~0.3 s for a 242 MB replay buffer, every checkpoint;
  /// buffer_bench's BM_WriteRead/1 against /0). Writer and reader must call
  /// bytes() with the same sizes in the same order, as every format here does.
  kWords,
};

/// Writes plain values to a stream, keeping an FNV-1a 64 checksum of all bytes.
class BinaryWriter {
 public:
  explicit BinaryWriter(std::ostream& out) : out_(out) {}
  void bytes(const void* data, std::size_t size);
  void u32(std::uint32_t value) { bytes(&value, sizeof value); }
  void i32(std::int32_t value) { bytes(&value, sizeof value); }
  void u64(std::uint64_t value) { bytes(&value, sizeof value); }
  void i64(std::int64_t value) { bytes(&value, sizeof value); }
  void f32(float value) { bytes(&value, sizeof value); }
  /// u64 size then the floats.
  void floats(const Eigen::Ref<const Eigen::VectorXf>& values);
  /// u64 length then the characters.
  void string(const std::string& value);
  /// Writes the running checksum (u64) and restarts it.
  void checksum();
  /// The checksum from here on (set it right after a checksum()).
  void set_checksum_kind(ChecksumKind kind) { kind_ = kind; }

 private:
  std::ostream& out_;
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
  ChecksumKind kind_ = ChecksumKind::kBytes;
};

/// Reads what BinaryWriter wrote; every failure throws ConfigError
/// "<source>: <field>: <problem>".
class BinaryReader {
 public:
  BinaryReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}
  void bytes(void* data, std::size_t size, const char* field);
  std::uint32_t u32(const char* field);
  std::int32_t i32(const char* field);
  std::uint64_t u64(const char* field);
  std::int64_t i64(const char* field);
  float f32(const char* field);
  /// Reads a u64 size (must equal expected_size, or be <= max_size when
  /// expected_size < 0) and that many floats, all finite, into out.
  void floats(Eigen::VectorXf& out, const char* field, Eigen::Index expected_size,
              Eigen::Index max_size = Eigen::Index{1} << 28);
  std::string string(const char* field, std::size_t max_size = 1 << 20);
  /// Reads a u64 and compares it with the checksum of the bytes read since the
  /// last checksum; restarts it.
  void checksum(const char* field);
  /// The checksum from here on, as the writer's (set it right after a checksum()).
  void set_checksum_kind(ChecksumKind kind) { kind_ = kind; }
  /// Throws unless the stream is exhausted.
  void expect_end();
  /// Throws ConfigError "<source>: <field>: <problem>".
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const;
  const std::string& source() const { return source_; }

 private:
  std::istream& in_;
  std::string source_;
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
  ChecksumKind kind_ = ChecksumKind::kBytes;
};

/// Appends an Adam state (step count, first and second moments).
void write_adam_state(BinaryWriter& writer, const AdamState& state);
/// Reads an Adam state for `size` parameters; a negative step count or second
/// moment fails naming `field`.
AdamState read_adam_state(BinaryReader& reader, Eigen::Index size, const char* field);

/// Every record starts with an 8-byte magic and a format version.
void write_magic_and_version(BinaryWriter& writer, const char (&magic)[8], std::uint32_t version);
/// Reads them and fails on field "magic" with `not_this` (e.g. "not an MACT
/// network file") or on "format_version" unless they are `magic` / `version`.
void read_magic_and_version(BinaryReader& reader, const char (&magic)[8], std::uint32_t version,
                            const std::string& not_this);

/// Learner checkpoints start with an 8-byte magic, a format version and the
/// observation and action sizes.
void write_checkpoint_header(BinaryWriter& writer, const char (&magic)[8], std::uint32_t version,
                             int obs_dim, int act_dim);
/// Reads that header and fails (naming the field) unless it carries `magic`
/// ("not a <kind> checkpoint"), `version` and the given sizes.
void read_checkpoint_header(BinaryReader& reader, const char (&magic)[8], std::uint32_t version,
                            int obs_dim, int act_dim, const char* kind);

/// Appends an Mlp record to a stream.
void write_mlp(BinaryWriter& writer, const Mlp& mlp, std::uint64_t obs_spec_hash,
               NetworkRole role);
/// Reads an Mlp record. expected_layer_sizes empty = any plausible sizes.
Mlp read_mlp(BinaryReader& reader, std::uint64_t expected_obs_spec_hash, NetworkRole expected_role,
             std::span<const int> expected_layer_sizes = {});

/// Writes one Mlp record to `path` atomically (temporary file + rename).
/// Throws ConfigError naming the file if it cannot be written.
void save_mlp(const std::string& path, const Mlp& mlp, std::uint64_t obs_spec_hash,
              NetworkRole role = NetworkRole::kGeneric);
/// Loads a file written by save_mlp; see the header comment for what is checked.
Mlp load_mlp(const std::string& path, std::uint64_t expected_obs_spec_hash,
             NetworkRole expected_role = NetworkRole::kGeneric,
             std::span<const int> expected_layer_sizes = {});

/// Writes `write(writer)` to `path` atomically; ConfigError naming the file on failure.
template <typename WriteFn>
void write_file_atomically(const std::string& path, WriteFn&& write);

}  // namespace mact::common

#include "common/nn/serialization_inl.h"
