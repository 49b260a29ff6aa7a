#include "common/nn/serialization.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/util/config_error.h"

namespace mact::common {
namespace {

static_assert(std::endian::native == std::endian::little, "file formats assume little-endian");

constexpr char kMlpMagic[8] = {'M', 'A', 'C', 'T', 'M', 'L', 'P', '\0'};
constexpr std::uint32_t kMaxLayers = 64;
constexpr std::int32_t kMaxLayerSize = 1 << 16;

std::uint64_t fnv1a(std::uint64_t hash, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::uint64_t fnv1a_words(std::uint64_t hash, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::size_t i = 0;
  for (; i + sizeof(std::uint64_t) <= size; i += sizeof(std::uint64_t)) {
    std::uint64_t word = 0;
    std::memcpy(&word, bytes + i, sizeof word);
    hash ^= word;
    hash *= 0x100000001b3ULL;
  }
  return fnv1a(hash, bytes + i, size - i);
}

std::uint64_t checksum_of(ChecksumKind kind, std::uint64_t hash, const void* data, std::size_t size) {
  return kind == ChecksumKind::kWords ? fnv1a_words(hash, data, size) : fnv1a(hash, data, size);
}

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;

}  // namespace

void BinaryWriter::bytes(const void* data, std::size_t size) {
  hash_ = checksum_of(kind_, hash_, data, size);
  out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

void BinaryWriter::floats(const Eigen::Ref<const Eigen::VectorXf>& values) {
  u64(static_cast<std::uint64_t>(values.size()));
  bytes(values.data(), static_cast<std::size_t>(values.size()) * sizeof(float));
}

void BinaryWriter::string(const std::string& value) {
  u64(value.size());
  bytes(value.data(), value.size());
}

void BinaryWriter::checksum() {
  const std::uint64_t value = hash_;
  out_.write(reinterpret_cast<const char*>(&value), sizeof value);
  hash_ = kFnvOffset;
}

void BinaryReader::fail(const std::string& field, const std::string& problem) const {
  throw ConfigError(source_ + ": " + field + ": " + problem);
}

void BinaryReader::bytes(void* data, std::size_t size, const char* field) {
  in_.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in_.gcount()) != size) fail(field, "file is truncated");
  hash_ = checksum_of(kind_, hash_, data, size);
}

std::uint32_t BinaryReader::u32(const char* field) {
  std::uint32_t value = 0;
  bytes(&value, sizeof value, field);
  return value;
}

std::int32_t BinaryReader::i32(const char* field) {
  std::int32_t value = 0;
  bytes(&value, sizeof value, field);
  return value;
}

std::uint64_t BinaryReader::u64(const char* field) {
  std::uint64_t value = 0;
  bytes(&value, sizeof value, field);
  return value;
}

std::int64_t BinaryReader::i64(const char* field) {
  std::int64_t value = 0;
  bytes(&value, sizeof value, field);
  return value;
}

float BinaryReader::f32(const char* field) {
  float value = 0;
  bytes(&value, sizeof value, field);
  return value;
}

void BinaryReader::floats(Eigen::VectorXf& out, const char* field, Eigen::Index expected_size,
                          Eigen::Index max_size) {
  const std::uint64_t size = u64(field);
  if (expected_size >= 0 && size != static_cast<std::uint64_t>(expected_size)) {
    fail(field, "has " + std::to_string(size) + " values, expected " +
                    std::to_string(expected_size));
  }
  if (expected_size < 0 && size > static_cast<std::uint64_t>(max_size)) {
    fail(field, "implausible size " + std::to_string(size));
  }
  out.resize(static_cast<Eigen::Index>(size));
  bytes(out.data(), static_cast<std::size_t>(size) * sizeof(float), field);
  if (!out.allFinite()) fail(field, "contains non-finite values");
}

std::string BinaryReader::string(const char* field, std::size_t max_size) {
  const std::uint64_t size = u64(field);
  if (size > max_size) fail(field, "implausible length " + std::to_string(size));
  std::string value(static_cast<std::size_t>(size), '\0');
  bytes(value.data(), value.size(), field);
  return value;
}

void BinaryReader::checksum(const char* field) {
  const std::uint64_t expected = hash_;
  std::uint64_t stored = 0;
  in_.read(reinterpret_cast<char*>(&stored), sizeof stored);
  if (in_.gcount() != sizeof stored) fail(field, "file is truncated");
  if (stored != expected) fail(field, "checksum mismatch (file corrupted)");
  hash_ = kFnvOffset;
}

void BinaryReader::expect_end() {
  if (in_.peek() != std::char_traits<char>::eof()) fail("end", "unexpected trailing bytes");
}

void write_mlp(BinaryWriter& writer, const Mlp& mlp, std::uint64_t obs_spec_hash,
               NetworkRole role) {
  write_magic_and_version(writer, kMlpMagic, kMlpFormatVersion);
  writer.u32(static_cast<std::uint32_t>(role));
  writer.u64(obs_spec_hash);
  writer.u32(static_cast<std::uint32_t>(mlp.layer_sizes().size()));
  for (const int size : mlp.layer_sizes()) writer.i32(size);
  writer.floats(mlp.parameters());
  writer.checksum();
}

Mlp read_mlp(BinaryReader& reader, std::uint64_t expected_obs_spec_hash, NetworkRole expected_role,
             std::span<const int> expected_layer_sizes) {
  read_magic_and_version(reader, kMlpMagic, kMlpFormatVersion, "not an MACT network file");
  const std::uint32_t role = reader.u32("role");
  if (role != static_cast<std::uint32_t>(expected_role)) {
    reader.fail("role", std::to_string(role) + ", expected " +
                            std::to_string(static_cast<std::uint32_t>(expected_role)));
  }
  const std::uint64_t hash = reader.u64("obs_spec_hash");
  if (hash != expected_obs_spec_hash) {
    std::ostringstream problem;
    problem << std::hex << "0x" << hash << ", expected 0x" << expected_obs_spec_hash
            << " (network trained on a different observation layout)";
    reader.fail("obs_spec_hash", problem.str());
  }
  const std::uint32_t count = reader.u32("layer_count");
  if (count < 2 || count > kMaxLayers) {
    reader.fail("layer_count", "implausible value " + std::to_string(count));
  }
  std::vector<int> sizes(count);
  std::int64_t total = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::int32_t size = reader.i32("layer_sizes");
    if (size < 1 || size > kMaxLayerSize) {
      reader.fail("layer_sizes", "implausible size " + std::to_string(size));
    }
    sizes[i] = size;
    if (i > 0) total += static_cast<std::int64_t>(sizes[i - 1]) * size + size;
  }
  if (!expected_layer_sizes.empty() &&
      !std::equal(sizes.begin(), sizes.end(), expected_layer_sizes.begin(),
                  expected_layer_sizes.end())) {
    std::ostringstream problem;
    problem << "{";
    for (std::size_t i = 0; i < sizes.size(); ++i) problem << (i ? "," : "") << sizes[i];
    problem << "}, expected {";
    for (std::size_t i = 0; i < expected_layer_sizes.size(); ++i) {
      problem << (i ? "," : "") << expected_layer_sizes[i];
    }
    problem << "}";
    reader.fail("layer_sizes", problem.str());
  }
  Mlp mlp(std::move(sizes));
  reader.floats(mlp.parameters(), "parameters", static_cast<Eigen::Index>(total));
  reader.checksum("checksum");
  return mlp;
}

void save_mlp(const std::string& path, const Mlp& mlp, std::uint64_t obs_spec_hash,
              NetworkRole role) {
  write_file_atomically(path, [&](BinaryWriter& writer) { write_mlp(writer, mlp, obs_spec_hash, role); });
}

Mlp load_mlp(const std::string& path, std::uint64_t expected_obs_spec_hash,
             NetworkRole expected_role, std::span<const int> expected_layer_sizes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open network file");
  BinaryReader reader(in, path);
  Mlp mlp = read_mlp(reader, expected_obs_spec_hash, expected_role, expected_layer_sizes);
  reader.expect_end();
  return mlp;
}

void write_adam_state(BinaryWriter& writer, const AdamState& state) {
  writer.i64(state.step);
  writer.floats(state.m);
  writer.floats(state.v);
}

AdamState read_adam_state(BinaryReader& reader, Eigen::Index size, const char* field) {
  AdamState state;
  state.step = reader.i64(field);
  if (state.step < 0) reader.fail(field, "negative step count");
  reader.floats(state.m, field, size);
  reader.floats(state.v, field, size);
  if ((state.v.array() < 0.0f).any()) reader.fail(field, "negative second moment");
  return state;
}

void write_magic_and_version(BinaryWriter& writer, const char (&magic)[8], std::uint32_t version) {
  writer.bytes(magic, sizeof magic);
  writer.u32(version);
}

void read_magic_and_version(BinaryReader& reader, const char (&magic)[8], std::uint32_t version,
                            const std::string& not_this) {
  char found[sizeof magic];
  reader.bytes(found, sizeof found, "magic");
  if (std::memcmp(found, magic, sizeof found) != 0) reader.fail("magic", not_this);
  const std::uint32_t found_version = reader.u32("format_version");
  if (found_version != version) {
    reader.fail("format_version", std::to_string(found_version) + ", this build reads " +
                                      std::to_string(version));
  }
}

void write_checkpoint_header(BinaryWriter& writer, const char (&magic)[8], std::uint32_t version,
                             int obs_dim, int act_dim) {
  write_magic_and_version(writer, magic, version);
  writer.i32(obs_dim);
  writer.i32(act_dim);
}

void read_checkpoint_header(BinaryReader& reader, const char (&magic)[8], std::uint32_t version,
                            int obs_dim, int act_dim, const char* kind) {
  read_magic_and_version(reader, magic, version, std::string("not a ") + kind + " checkpoint");
  const std::int32_t found_obs = reader.i32("obs_dim");
  const std::int32_t found_act = reader.i32("act_dim");
  if (found_obs != obs_dim || found_act != act_dim) {
    reader.fail("obs_dim/act_dim", std::to_string(found_obs) + "/" + std::to_string(found_act) +
                                       ", expected " + std::to_string(obs_dim) + "/" +
                                       std::to_string(act_dim));
  }
}

}  // namespace mact::common
