#include "datasets/mat_file_bytes.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <zlib.h>

namespace hf::datasets {

namespace {
constexpr std::size_t kChunkBytes = 1 << 16;
}

void MatElementBytes::skip(std::uint64_t n) {
  unsigned char scratch[16384];
  while (n > 0) {
    const std::size_t step = static_cast<std::size_t>(std::min<std::uint64_t>(n, sizeof scratch));
    read(scratch, step);
    n -= step;
  }
}

MatStoredBytes::MatStoredBytes(std::FILE* file, long offset, std::uint64_t length) : file_(file), left_(length) {
  if (std::fseek(file_, offset, SEEK_SET) != 0) throw core::Error(fmt::format("cannot seek to offset {}", offset));
}

void MatStoredBytes::read(unsigned char* out, std::size_t n) {
  if (n > left_) throw core::Error(fmt::format("needs {} bytes at byte {} of the element, which has {}", n, position_, position_ + left_));
  if (std::fread(out, 1, n, file_) != n) throw core::Error(fmt::format("the file ends at byte {} of the element", position_));
  left_ -= n;
  position_ += n;
}

void MatStoredBytes::skip(std::uint64_t n) {
  if (n > left_) throw core::Error(fmt::format("needs {} bytes at byte {} of the element, which has {}", n, position_, position_ + left_));
  if (std::fseek(file_, static_cast<long>(n), SEEK_CUR) != 0) throw core::Error(fmt::format("cannot seek past byte {} of the element", position_));
  left_ -= n;
  position_ += n;
}

MatInflatedBytes::MatInflatedBytes(std::FILE* file, long offset, std::uint64_t length)
    : file_(file), compressed_left_(length), z_(std::make_unique<z_stream_s>()) {
  if (std::fseek(file_, offset, SEEK_SET) != 0) throw core::Error(fmt::format("cannot seek to offset {}", offset));
  *z_ = z_stream_s{};
  if (inflateInit(z_.get()) != Z_OK) throw core::Error("zlib cannot start inflating");
}

MatInflatedBytes::~MatInflatedBytes() { inflateEnd(z_.get()); }

std::size_t MatInflatedBytes::inflate_into(unsigned char* out, std::size_t n) {
  z_->next_out = out;
  z_->avail_out = static_cast<uInt>(n);
  while (z_->avail_out > 0 && !ended_) {
    if (z_->avail_in == 0 && compressed_left_ > 0) {
      input_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(compressed_left_, kChunkBytes)));
      if (std::fread(input_.data(), 1, input_.size(), file_) != input_.size())
        throw core::Error("the file ends inside the compressed data");
      compressed_left_ -= input_.size();
      z_->next_in = input_.data();
      z_->avail_in = static_cast<uInt>(input_.size());
    }
    const int rc = inflate(z_.get(), Z_NO_FLUSH);
    if (rc == Z_STREAM_END) {
      ended_ = true;  // zlib has verified the Adler-32 of everything inflated
    } else if (rc == Z_BUF_ERROR && z_->avail_in == 0 && compressed_left_ == 0) {
      throw core::Error(fmt::format("the compressed data is cut short after {} inflated bytes", z_->total_out));
    } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
      throw core::Error(fmt::format("the compressed data is corrupt after {} inflated bytes (zlib: {})", z_->total_out,
                              z_->msg ? z_->msg : zError(rc)));
    }
  }
  return n - z_->avail_out;
}

void MatInflatedBytes::read(unsigned char* out, std::size_t n) {
  const std::size_t got = inflate_into(out, n);
  if (got < n)
    throw core::Error(fmt::format("needs {} bytes at byte {} of the element, whose compressed data inflates to {}", n,
                            position_, position_ + got));
  position_ += n;
}

std::uint64_t MatInflatedBytes::finish() {
  std::vector<unsigned char> scratch(4096);
  std::uint64_t extra = 0;
  while (!ended_) extra += inflate_into(scratch.data(), scratch.size());
  return extra;
}

}  // namespace hf::datasets
