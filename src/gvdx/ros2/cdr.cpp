#include "gvdx/ros2/cdr.h"

#include <bit>
#include <cstring>

namespace gvdx {

static_assert(std::endian::native == std::endian::little, "CdrWriter writes host order as LE");

// The encapsulation header's fields (big endian): CDR_LE = 0x0001, options 0.
constexpr std::size_t kHeaderBytes = 4;

CdrWriter::CdrWriter() : buf_{0x00, 0x01, 0x00, 0x00} {}

void CdrWriter::raw(const void* v, std::size_t size, std::size_t alignment) {
  const std::size_t offset = buf_.size() - kHeaderBytes;
  buf_.resize(buf_.size() + (alignment - offset % alignment) % alignment, 0);
  const auto* p = static_cast<const std::uint8_t*>(v);
  buf_.insert(buf_.end(), p, p + size);
}

void CdrWriter::string(const std::string& s) {
  u32(std::uint32_t(s.size() + 1));
  bytes(s.c_str(), s.size() + 1);
}

void CdrWriter::bytes(const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  buf_.insert(buf_.end(), p, p + n);
}

}  // namespace gvdx
