#include "formats/byte_reader.h"

#include <algorithm>

namespace sinew {

void ByteReader::take(unsigned char* out, std::size_t size, std::string_view what) {
  if (remaining() < size) {
    fail("truncated: the file ends at byte " + std::to_string(bytes_.size()) + ", inside " +
         std::string(what));
  }
  std::copy(bytes_.begin() + offset_, bytes_.begin() + offset_ + size, out);
  if (big_endian_) std::reverse(out, out + size);
  offset_ += size;
}

void ByteReader::fail(const std::string& message) const { throw Error({file_name_, 0}, message); }

}  // namespace sinew
