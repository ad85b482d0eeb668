#pragma once
// A ROS 2 CDR writer (XCDR1, little endian, as rmw_cyclonedds and rmw_fastrtps serialise): for
// recordings, which need the bytes of a message without a DDS stack (gvdx explore --record).

#include <cstdint>
#include <string>
#include <vector>

namespace gvdx {

class CdrWriter {
 public:
  /// Starts with the encapsulation header: plain CDR, little endian.
  CdrWriter();
  void u8(std::uint8_t v) { raw(&v, 1, 1); }
  void i8(std::int8_t v) { raw(&v, 1, 1); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void i32(std::int32_t v) { raw(&v, 4, 4); }
  void u32(std::uint32_t v) { raw(&v, 4, 4); }
  void f32(float v) { raw(&v, 4, 4); }
  void f64(double v) { raw(&v, 8, 8); }
  /// Length (with the terminating NUL), bytes, NUL.
  void string(const std::string& s);
  /// The element count that starts every sequence.
  void sequenceLength(std::size_t n) { u32(std::uint32_t(n)); }
  /// n 1-byte values as they are (after their sequenceLength).
  void bytes(const void* data, std::size_t n);
  /// The message: header and payload (no trailing padding).
  const std::vector<std::uint8_t>& data() const { return buf_; }

 private:
  // Primitives are aligned to their size, counted from the end of the header.
  void raw(const void* v, std::size_t size, std::size_t alignment);
  std::vector<std::uint8_t> buf_;
};

}  // namespace gvdx
