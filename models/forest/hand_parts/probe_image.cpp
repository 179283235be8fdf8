#include "models/forest/hand_parts/probe_image.hpp"

#include <algorithm>
#include <cmath>

namespace hf::forest {

ProbeImage::ProbeImage(const datasets::DepthImage& depth, std::span<const std::uint8_t> mask, std::uint16_t background_depth_mm,
                       ProbeRatios ratios)
    : background_mm_(background_depth_mm), ratios_(ratios) {
  const int w = depth.width(), h = depth.height();
  auto keep = [&](int x, int y) {
    return depth.valid(x, y) && (mask.empty() || mask[static_cast<std::size_t>(y) * w + x] != 0);
  };
  int x1 = -1, y1 = -1, x0 = w, y0 = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (keep(x, y)) {
        x0 = std::min(x0, x), x1 = std::max(x1, x);
        y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  if (x1 < 0) return;  // nothing kept: every probe reads background
  x0_ = x0, y0_ = y0, width_ = x1 - x0 + 1, height_ = y1 - y0 + 1;
  // One element past the crop, so that a 32-bit gather of the last pixel stays inside
  // (depth_probe_block.cpp).
  depth_mm_.assign(static_cast<std::size_t>(width_) * height_ + 1, background_mm_);
  const float max_mm = static_cast<float>(background_mm_) - 1.0f;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (keep(x, y))
        depth_mm_[static_cast<std::size_t>(y - y0) * width_ + (x - x0)] =
            static_cast<std::uint16_t>(std::clamp(std::lround(depth.depth_mm(x, y)), 1l, static_cast<long>(max_mm)));
}

}  // namespace hf::forest
