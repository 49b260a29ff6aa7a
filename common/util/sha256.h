#pragma once
/// SHA-256 (FIPS 180-4) of bytes and of files, as `sha256sum` prints it: what
/// names a policy file in a result row, so that a table can be traced to the
/// exact file that produced it.
///
///   Sha256 hash;
///   hash.update(data, size);            // any number of times
///   const std::string hex = hash.hex(); // 64 lower-case hex digits
///   sha256_file_hex("runs/mact/policy.bin") == the first field of `sha256sum` of it

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace mact::common {

class Sha256 {
 public:
  Sha256();
  /// Adds `size` bytes; the digest is that of everything added, in order.
  void update(const void* data, std::size_t size);
  /// The digest (32 bytes). Ends the hash: call no update() after it.
  std::array<std::uint8_t, 32> digest();
  /// digest() as 64 lower-case hex digits.
  std::string hex();

 private:
  void compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> block_{};
  std::size_t block_size_ = 0;  ///< bytes waiting in block_
  std::uint64_t total_bytes_ = 0;
};

/// SHA-256 of the file's bytes, 64 lower-case hex digits; throws ConfigError
/// naming the file when it cannot be read.
std::string sha256_file_hex(const std::string& path);

}  // namespace mact::common
