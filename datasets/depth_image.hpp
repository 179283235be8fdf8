#pragma once
// Depth in millimetres with an explicit validity mask. Each dataset marks missing readings with
// its own sentinel (ICVL/CVAR 32001 and 0, NYU 2001, synthetic 0); loaders turn those into
// invalid pixels here, so no later stage ever sees a sentinel as a depth.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace hf::datasets {

// Non-owning, cheap-to-copy view of a rectangular region of a depth image.
class DepthView {
 public:
  DepthView() = default;
  DepthView(const float* depth_mm, const std::uint8_t* valid, int width, int height, std::ptrdiff_t stride)
      : depth_(depth_mm), valid_(valid), width_(width), height_(height), stride_(stride) {}
  int width() const { return width_; }
  int height() const { return height_; }
  bool valid(int u, int v) const { return valid_[v * stride_ + u] != 0; }
  float depth_mm(int u, int v) const { return depth_[v * stride_ + u]; }
  // Depth or `fallback_mm` where the pixel is invalid or outside the view.
  float depth_or(int u, int v, float fallback_mm) const {
    if (u < 0 || v < 0 || u >= width_ || v >= height_) return fallback_mm;
    const std::ptrdiff_t i = v * stride_ + u;
    return valid_[i] ? depth_[i] : fallback_mm;
  }
  // Sub-rectangle [u0, u0+w) x [v0, v0+h), clamped to the view.
  DepthView crop(int u0, int v0, int w, int h) const;

 private:
  const float* depth_ = nullptr;
  const std::uint8_t* valid_ = nullptr;
  int width_ = 0, height_ = 0;
  std::ptrdiff_t stride_ = 0;
};

class DepthImage {
 public:
  DepthImage() = default;
  DepthImage(int width, int height);  // all pixels invalid

  // From raw sensor values: depth_mm = raw * scale_mm; any raw value listed in `invalid_raw`
  // (and raw 0 when `zero_is_invalid`) becomes an invalid pixel.
  static DepthImage from_raw(std::span<const std::uint16_t> raw, int width, int height, double scale_mm,
                             std::span<const std::uint16_t> invalid_raw, bool zero_is_invalid = true);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return depth_mm_.size(); }
  bool empty() const { return depth_mm_.empty(); }

  bool valid(int u, int v) const { return valid_[index(u, v)] != 0; }
  float depth_mm(int u, int v) const { return depth_mm_[index(u, v)]; }
  void set(int u, int v, float depth_mm) {
    depth_mm_[index(u, v)] = depth_mm;
    valid_[index(u, v)] = 1;
  }
  void invalidate(int u, int v) {
    depth_mm_[index(u, v)] = 0.0f;
    valid_[index(u, v)] = 0;
  }

  std::span<const float> depth_mm() const { return depth_mm_; }
  std::span<const std::uint8_t> valid_mask() const { return valid_; }
  std::size_t valid_count() const;
  DepthView view() const { return {depth_mm_.data(), valid_.data(), width_, height_, width_}; }

  // Rounded to whole millimetres for 16-bit storage; invalid pixels and out-of-range depths
  // become `invalid_raw`.
  std::vector<std::uint16_t> to_raw_mm(std::uint16_t invalid_raw) const;

  // Minimum and maximum valid depth (0, 0 when no pixel is valid).
  std::pair<float, float> depth_range_mm() const;

 private:
  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width_ + u; }
  int width_ = 0, height_ = 0;
  std::vector<float> depth_mm_;      // 0 where invalid
  std::vector<std::uint8_t> valid_;  // 1 = valid reading
};

}  // namespace hf::datasets
