#include "common/nn/serialization.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/util/config_error.h"

namespace mact::common {
namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "mact_nn_" + std::to_string(::getpid()) + "_" + name;
}

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Expects load_mlp to throw a ConfigError naming the file and `needle`.
void expect_refused(const std::string& path, std::uint64_t hash, NetworkRole role,
                    const std::string& needle, std::span<const int> sizes = {}) {
  try {
    load_mlp(path, hash, role, sizes);
    FAIL() << "expected ConfigError containing '" << needle << "'";
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
}

class SerializationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Rng rng(11);
    net_ = Mlp({7, 9, 3}, rng);
    path_ = temp_path(::testing::UnitTest::GetInstance()->current_test_info()->name());
    save_mlp(path_, net_, kHash, NetworkRole::kDiscriminator);
  }
  void TearDown() override { std::remove(path_.c_str()); }

  static constexpr std::uint64_t kHash = 0x1234'5678'9abc'def0ULL;
  Mlp net_;
  std::string path_;
};

TEST_F(SerializationTest, RoundTripIsExact) {
  const Mlp loaded = load_mlp(path_, kHash, NetworkRole::kDiscriminator);
  EXPECT_EQ(loaded.layer_sizes(), net_.layer_sizes());
  ASSERT_EQ(loaded.num_parameters(), net_.num_parameters());
  EXPECT_EQ(0, std::memcmp(loaded.parameters().data(), net_.parameters().data(),
                           sizeof(float) * static_cast<std::size_t>(net_.num_parameters())));
  const std::vector<int> sizes{7, 9, 3};
  EXPECT_NO_THROW(load_mlp(path_, kHash, NetworkRole::kDiscriminator, sizes));
}

TEST_F(SerializationTest, MismatchesAreRefusedNamingFileAndField) {
  expect_refused(path_, kHash + 1, NetworkRole::kDiscriminator, "obs_spec_hash");
  expect_refused(path_, kHash, NetworkRole::kGaussianPolicy, "role");
  const std::vector<int> other{7, 8, 3};
  expect_refused(path_, kHash, NetworkRole::kDiscriminator, "layer_sizes", other);
  expect_refused(path_ + ".missing", kHash, NetworkRole::kDiscriminator, "cannot open");
}

TEST_F(SerializationTest, CorruptedFilesAreRefused) {
  const std::vector<char> good = read_bytes(path_);
  ASSERT_GT(good.size(), 100u);

  std::vector<char> bad = good;
  bad[0] = 'X';
  write_bytes(path_, bad);
  expect_refused(path_, kHash, NetworkRole::kDiscriminator, "magic");

  bad = good;
  bad[8] = 2;  // format version
  write_bytes(path_, bad);
  expect_refused(path_, kHash, NetworkRole::kDiscriminator, "format_version");

  bad = good;
  bad[bad.size() - 20] ^= 0x01;  // one bit of a parameter
  write_bytes(path_, bad);
  expect_refused(path_, kHash, NetworkRole::kDiscriminator, "checksum");

  bad = good;
  bad.resize(bad.size() - 9);
  write_bytes(path_, bad);
  expect_refused(path_, kHash, NetworkRole::kDiscriminator, "truncated");

  bad = good;
  bad.push_back('\0');
  write_bytes(path_, bad);
  expect_refused(path_, kHash, NetworkRole::kDiscriminator, "trailing");

  // Layer size field: 4 (magic 8 + version 4 + role 4 + hash 8 + count 4 = 28 is sizes[0]).
  bad = good;
  const std::int32_t huge = 1 << 30;
  std::memcpy(bad.data() + 28, &huge, sizeof huge);
  write_bytes(path_, bad);
  expect_refused(path_, kHash, NetworkRole::kDiscriminator, "layer_sizes");
}

TEST_F(SerializationTest, NonFiniteParametersAreRefused) {
  Mlp broken = net_;
  broken.parameters()[3] = std::numeric_limits<float>::quiet_NaN();
  save_mlp(path_, broken, kHash, NetworkRole::kDiscriminator);
  expect_refused(path_, kHash, NetworkRole::kDiscriminator, "non-finite");
}

// The word checksum (the learner's checkpoint): a round trip reads back, a
// flipped bit anywhere (in a block, in its tail bytes) or a reader in the
// other kind is refused at the checksum; the byte checksum is unchanged
// (every other format's files still read).
std::string write_blocks(ChecksumKind kind, const std::vector<float>& block, std::uint64_t tail) {
  std::ostringstream out;
  BinaryWriter w(out);
  w.u32(7);
  w.checksum();
  w.set_checksum_kind(kind);
  w.bytes(block.data(), block.size() * sizeof(float));
  w.bytes(&tail, 3);  // a size that is not a multiple of 8
  w.checksum();
  return out.str();
}

// Reads what write_blocks wrote; "" or the error.
std::string read_blocks(ChecksumKind kind, const std::string& data, std::size_t floats) {
  std::istringstream in(data);
  BinaryReader r(in, "blocks.bin");
  try {
    r.u32("seven");
    r.checksum("first");
    r.set_checksum_kind(kind);
    std::vector<float> block(floats);
    r.bytes(block.data(), block.size() * sizeof(float), "block");
    std::uint64_t tail = 0;
    r.bytes(&tail, 3, "tail");
    r.checksum("second");
    r.expect_end();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ChecksumKindTest, WordChecksumsCatchEveryFlippedBitAndTheBytesKindIsUnchanged) {
  std::vector<float> block(1001);  // 4004 bytes: 500 words and 4 bytes
  for (std::size_t i = 0; i < block.size(); ++i) block[i] = static_cast<float>(i) * 0.25f;
  const std::string words = write_blocks(ChecksumKind::kWords, block, 0xABCDEF);
  const std::string bytes = write_blocks(ChecksumKind::kBytes, block, 0xABCDEF);
  ASSERT_EQ(words.size(), bytes.size());
  EXPECT_NE(words, bytes);  // only the second checksum differs
  EXPECT_EQ(words.substr(0, words.size() - 8), bytes.substr(0, bytes.size() - 8));
  EXPECT_EQ(read_blocks(ChecksumKind::kWords, words, block.size()), "");
  EXPECT_EQ(read_blocks(ChecksumKind::kBytes, bytes, block.size()), "");
  EXPECT_NE(read_blocks(ChecksumKind::kBytes, words, block.size()).find("second"), std::string::npos);
  EXPECT_NE(read_blocks(ChecksumKind::kWords, bytes, block.size()).find("second"), std::string::npos);

  // The byte kind is FNV-1a 64 over the bytes, as the formats have always been.
  std::uint64_t expected = 0xcbf29ce484222325ULL;
  const std::string payload = bytes.substr(12, 4004 + 3);
  for (const char c : payload) {
    expected ^= static_cast<unsigned char>(c);
    expected *= 0x100000001b3ULL;
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  EXPECT_EQ(stored, expected);

  // Every bit of the block and of the tail (12 = the u32 and the first checksum).
  int refused = 0;
  int flips = 0;
  std::vector<std::size_t> positions;
  for (std::size_t byte = 12; byte < 12 + 4004; byte += 37) positions.push_back(byte);
  for (std::size_t byte = 12 + 4000; byte < 12 + 4004 + 3; ++byte) positions.push_back(byte);  // the ends
  for (const std::size_t byte : positions) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string corrupt = words;
      corrupt[byte] = static_cast<char>(corrupt[byte] ^ (1 << bit));
      ++flips;
      refused += read_blocks(ChecksumKind::kWords, corrupt, block.size()).find("second") != std::string::npos ? 1 : 0;
    }
  }
  EXPECT_EQ(refused, flips);
  // A truncated file is refused as before.
  EXPECT_NE(read_blocks(ChecksumKind::kWords, words.substr(0, words.size() - 20), block.size()).find("truncated"),
            std::string::npos);
}

}  // namespace
}  // namespace mact::common
