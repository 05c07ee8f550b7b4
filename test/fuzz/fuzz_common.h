// Shared pieces of the libFuzzer targets (test/fuzz/README.md).
#ifndef QUADPART_TEST_FUZZ_FUZZ_COMMON_H
#define QUADPART_TEST_FUZZ_FUZZ_COMMON_H

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fuzz {

//! Writes `data` to a file of this process under the temporary folder (TMPDIR) with
//! extension `ext` and returns its path: the readers under test take paths. The file
//! is overwritten by the next input, so a crashing input leaves one file behind.
inline std::string temporary_file(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  static const std::string stem = (std::filesystem::temp_directory_path() /
                                   ("quadpart_fuzz_" + std::to_string(static_cast<long>(::getpid())))).string();
  const std::string path = stem + "." + ext;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

//! A property the target checks: aborts (a finding) with the message when it fails.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz: property failed: %s\n", what);
    std::abort();
  }
}

//! Reads the bytes of an input in order; past the end, every read gives 0.
class Byte_reader {
public:
  Byte_reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::size_t remaining() const { return empty() ? 0 : size_ - pos_; }
  std::uint8_t byte() { return empty() ? 0 : data_[pos_++]; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
  double raw_double() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(byte()) << (8 * i);
    double x;
    static_assert(sizeof x == sizeof bits, "IEEE double");
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }

private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

} // namespace fuzz

#endif
