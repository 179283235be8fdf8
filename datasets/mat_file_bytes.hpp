#pragma once
// Forward-only readers of the bytes of one top-level element of a Level-5 MAT file: either the
// element's bytes as stored (miMATRIX) or the inflated bytes of a zlib stream (miCOMPRESSED). The
// structure check (mat_file_check.hpp) walks a variable through them before matio reads it. Both
// stop at the element's end: nothing a header claims makes them read, or allocate, beyond it.
// Failures throw hf::core::Error with a message fragment; the caller prefixes file and variable.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

struct z_stream_s;

namespace hf::datasets {

class MatElementBytes {
 public:
  virtual ~MatElementBytes() = default;
  // Exactly `n` bytes into `out`, or throws when the element ends first.
  virtual void read(unsigned char* out, std::size_t n) = 0;
  // Passes over `n` bytes, or throws when the element ends first.
  virtual void skip(std::uint64_t n);
  // Bytes handed out by read() and skip() so far.
  std::uint64_t position() const { return position_; }

 protected:
  std::uint64_t position_ = 0;
};

// The `length` bytes at `offset` of an open file.
class MatStoredBytes : public MatElementBytes {
 public:
  MatStoredBytes(std::FILE* file, long offset, std::uint64_t length);
  void read(unsigned char* out, std::size_t n) override;
  void skip(std::uint64_t n) override;  // seeks: stored data need not be read to be passed

 private:
  std::FILE* file_;
  std::uint64_t left_;
};

// The inflated bytes of the zlib stream held in the `length` bytes at `offset` (RFC 1950/1951).
// The stream's Adler-32 check is verified when its end is reached (finish()).
class MatInflatedBytes : public MatElementBytes {
 public:
  MatInflatedBytes(std::FILE* file, long offset, std::uint64_t length);
  ~MatInflatedBytes() override;
  MatInflatedBytes(const MatInflatedBytes&) = delete;
  MatInflatedBytes& operator=(const MatInflatedBytes&) = delete;
  void read(unsigned char* out, std::size_t n) override;
  // Inflates to the end of the stream (checking its Adler-32) and returns how many bytes followed
  // what read() and skip() consumed.
  std::uint64_t finish();

 private:
  // Inflates into [out, out + n); returns the bytes produced (fewer only at the stream's end).
  std::size_t inflate_into(unsigned char* out, std::size_t n);
  std::FILE* file_;
  std::uint64_t compressed_left_;
  std::unique_ptr<z_stream_s> z_;
  std::vector<unsigned char> input_;
  bool ended_ = false;
};

}  // namespace hf::datasets
