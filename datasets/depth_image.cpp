#include "datasets/depth_image.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace hf::datasets {

DepthView DepthView::crop(int u0, int v0, int w, int h) const {
  const int ua = std::clamp(u0, 0, width_), va = std::clamp(v0, 0, height_);
  const int ub = std::clamp(u0 + w, ua, width_), vb = std::clamp(v0 + h, va, height_);
  const std::ptrdiff_t offset = va * stride_ + ua;
  return {depth_ + offset, valid_ + offset, ub - ua, vb - va, stride_};
}

DepthImage::DepthImage(int width, int height)
    : width_(width), height_(height),
      depth_mm_(static_cast<std::size_t>(width) * height, 0.0f),
      valid_(static_cast<std::size_t>(width) * height, 0) {
  if (width < 0 || height < 0) throw core::Error(fmt::format("depth image size {}x{} is negative", width, height));
}

DepthImage DepthImage::from_raw(std::span<const std::uint16_t> raw, int width, int height, double scale_mm,
                                std::span<const std::uint16_t> invalid_raw, bool zero_is_invalid) {
  if (raw.size() != static_cast<std::size_t>(width) * height)
    throw core::Error(fmt::format("depth buffer holds {} values, expected {}x{}", raw.size(), width, height));
  DepthImage img(width, height);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::uint16_t r = raw[i];
    if ((zero_is_invalid && r == 0) || std::find(invalid_raw.begin(), invalid_raw.end(), r) != invalid_raw.end())
      continue;
    img.depth_mm_[i] = static_cast<float>(r * scale_mm);
    img.valid_[i] = 1;
  }
  return img;
}

std::size_t DepthImage::valid_count() const {
  return static_cast<std::size_t>(std::count(valid_.begin(), valid_.end(), std::uint8_t{1}));
}

std::vector<std::uint16_t> DepthImage::to_raw_mm(std::uint16_t invalid_raw) const {
  std::vector<std::uint16_t> raw(depth_mm_.size(), invalid_raw);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!valid_[i]) continue;
    const float d = std::round(depth_mm_[i]);
    if (d >= 1.0f && d < 65535.0f && static_cast<std::uint16_t>(d) != invalid_raw) raw[i] = static_cast<std::uint16_t>(d);
  }
  return raw;
}

std::pair<float, float> DepthImage::depth_range_mm() const {
  float lo = std::numeric_limits<float>::max(), hi = 0.0f;
  bool any = false;
  for (std::size_t i = 0; i < depth_mm_.size(); ++i) {
    if (!valid_[i]) continue;
    any = true;
    lo = std::min(lo, depth_mm_[i]);
    hi = std::max(hi, depth_mm_[i]);
  }
  return any ? std::pair{lo, hi} : std::pair{0.0f, 0.0f};
}

}  // namespace hf::datasets
