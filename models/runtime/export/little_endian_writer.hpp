#pragma once
// Appends little-endian values to a byte string, whatever the host's byte order: the writing half
// of the runtime format (docs/runtime_format.md), whose reader decodes byte by byte too.
#include <cstdint>
#include <cstring>
#include <string>

namespace hf::runtime {

class LittleEndianWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    u32(u);
  }
  void f32(float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    u32(u);
  }
  void f64(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    u64(u);
  }
  void raw(const std::string& s) { bytes_ += s; }
  // Zero bytes up to the next multiple of `alignment`.
  void pad_to(std::size_t alignment) {
    while (bytes_.size() % alignment != 0) u8(0);
  }
  std::size_t size() const { return bytes_.size(); }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

}  // namespace hf::runtime
