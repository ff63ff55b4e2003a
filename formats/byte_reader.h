#pragma once
// Binary mesh data (binary PLY and STL): typed little- or big-endian values read from a byte
// string with every read checked against its end.

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "lib/core/error.h"

namespace sinew {

class ByteReader {
 public:
  // `bytes` must outlive the reader; reading starts at `offset`.
  ByteReader(std::string file_name, std::string_view bytes, std::size_t offset, bool big_endian)
      : file_name_(std::move(file_name)), bytes_(bytes), offset_(offset), big_endian_(big_endian) {}

  std::size_t offset() const { return offset_; }
  std::size_t remaining() const { return bytes_.size() - offset_; }

  // The next `sizeof(T)` bytes as a T (an integer or floating-point type); past the end, an
  // Error "truncated: ... <what>".
  template <class T>
  T read(std::string_view what) {
    unsigned char raw[sizeof(T)];
    take(raw, sizeof(T), what);
    T value;
    static_assert(sizeof value == sizeof raw);
    std::memcpy(&value, raw, sizeof raw);
    return value;
  }

  [[noreturn]] void fail(const std::string& message) const;

 private:
  // Copies `size` bytes into `out`, in little-endian order (the order of the machines sinew
  // runs on: x86-64, arm64).
  void take(unsigned char* out, std::size_t size, std::string_view what);

  std::string file_name_;
  std::string_view bytes_;
  std::size_t offset_;
  bool big_endian_;
};

}  // namespace sinew
