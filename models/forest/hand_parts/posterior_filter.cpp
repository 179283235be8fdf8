#include "models/forest/hand_parts/posterior_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace hf::forest {

namespace {
// One pass of the separable filter: row i of `out` = mean of the rows of `in` whose pixels lie
// within r_px[i] steps of pixel i along (dx, dy) and within the depth gate of pixel i.
void filter_pass(const std::vector<std::int32_t>& slot, std::span<const float> depth_mm, int width_px,
                 int height_px, std::span<const std::uint32_t> pixel, const std::vector<int>& r_px, float gate_mm,
                 int C, bool along_rows, const std::vector<float>& in, std::vector<float>& out) {
  out.assign(in.size(), 0.0f);
  for (std::size_t i = 0; i < pixel.size(); ++i) {
    const int x = static_cast<int>(pixel[i] % static_cast<std::uint32_t>(width_px));
    const int y = static_cast<int>(pixel[i] / static_cast<std::uint32_t>(width_px));
    const float d = depth_mm[pixel[i]];
    const int r = r_px[i];
    const int lo = along_rows ? std::max(0, x - r) : std::max(0, y - r);
    const int hi = along_rows ? std::min(width_px - 1, x + r) : std::min(height_px - 1, y + r);
    float* o = out.data() + i * C;
    int votes = 0;
    for (int k = lo; k <= hi; ++k) {
      const std::size_t q = along_rows ? static_cast<std::size_t>(y) * width_px + k
                                       : static_cast<std::size_t>(k) * width_px + x;
      const std::int32_t j = slot[q];
      if (j < 0 || std::fabs(depth_mm[q] - d) > gate_mm) continue;
      const float* row = in.data() + static_cast<std::size_t>(j) * C;
      for (int c = 0; c < C; ++c) o[c] += row[c];
      ++votes;
    }
    // votes >= 1: the centre pixel itself is classified and within its own gate.
    const float inv = 1.0f / static_cast<float>(votes);
    for (int c = 0; c < C; ++c) o[c] *= inv;
  }
}
}  // namespace

void filter_posteriors(const PosteriorFilter& filter, std::span<const float> depth_mm, int width_px, int height_px,
                       double focal_px, std::span<const std::uint32_t> pixel, int class_count,
                       std::vector<float>& posterior) {
  if (!filter.enabled() || pixel.empty()) return;
  std::vector<std::int32_t> slot(static_cast<std::size_t>(width_px) * height_px, -1);
  for (std::size_t i = 0; i < pixel.size(); ++i) slot[pixel[i]] = static_cast<std::int32_t>(i);
  // The window's half-width in pixels at each pixel's depth: the same metric size at any distance.
  std::vector<int> r_px(pixel.size());
  for (std::size_t i = 0; i < pixel.size(); ++i)
    r_px[i] = static_cast<int>(std::lround(filter.radius_mm * focal_px / std::max(1.0f, depth_mm[pixel[i]])));
  const float gate = static_cast<float>(filter.depth_gate_mm);
  std::vector<float> rows;
  filter_pass(slot, depth_mm, width_px, height_px, pixel, r_px, gate, class_count, true, posterior, rows);
  filter_pass(slot, depth_mm, width_px, height_px, pixel, r_px, gate, class_count, false, rows, posterior);
}

}  // namespace hf::forest
