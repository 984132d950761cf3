// SHA-256 (FIPS 180-4) of bytes and files: the digests a results file records of the
// problem and of every catalogue file the run read, so that `merge` can refuse shards
// computed against different inputs.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace springopt {

/// SHA-256 of bytes given in pieces (a text written as it is made, output_file.hpp):
/// update() as often as needed, then hex() once. The digest of the concatenated pieces
/// equals sha256_hex of the whole (tests/test_results_stream.cpp).
class Sha256 {
 public:
  void update(std::string_view bytes);
  /// Lower-case hex digest of everything given; ends the computation (update() after
  /// hex() throws std::logic_error).
  std::string hex();

 private:
  std::array<std::uint32_t, 8> h_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                     0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  unsigned char block_[64] = {0};
  std::size_t filled_ = 0;      // bytes in block_
  std::uint64_t length_ = 0;    // bytes given in all
  bool done_ = false;
};

/// Lower-case hex SHA-256 of `bytes`.
std::string sha256_hex(const std::string& bytes);

/// SHA-256 of a file's bytes; throws InputError naming the file if it cannot be read.
std::string sha256_file(const std::string& file);

}  // namespace springopt
