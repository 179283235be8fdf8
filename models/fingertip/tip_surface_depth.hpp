#pragma once
// The depth of the visible surface at a fingertip's pixel: the median of the usable depths within
// `radius_px` of (u, v). One function for the estimator (blob pixels of the cloud) and for the
// evaluation's ceiling (valid pixels of the frame), so that the ceiling reads depth exactly as the
// estimator does. The median, not the nearest or a front-cluster mean: on P1/P3 it put the most
// annotated tips within 15 mm of the rules compared (the figures are in models/fingertip/README.md).
#include <algorithm>
#include <array>
#include <cstddef>

namespace hf::fingertip {

// depth_at(u, v) returns the depth in mm, or <= 0 for a pixel that must not be read. Returns 0
// when no pixel of the disc is usable.
template <typename DepthAt>
double median_surface_depth_mm(int u, int v, int radius_px, DepthAt&& depth_at) {
  constexpr int kMaxRadius = 6;
  const int r = std::clamp(radius_px, 0, kMaxRadius);
  std::array<float, (2 * kMaxRadius + 1) * (2 * kMaxRadius + 1)> depths;
  std::size_t n = 0;
  for (int dv = -r; dv <= r; ++dv)
    for (int du = -r; du <= r; ++du) {
      if (du * du + dv * dv > r * r) continue;
      const float d = depth_at(u + du, v + dv);
      if (d > 0) depths[n++] = d;
    }
  if (n == 0) return 0;
  std::nth_element(depths.begin(), depths.begin() + n / 2, depths.begin() + n);
  return depths[n / 2];
}

}  // namespace hf::fingertip
