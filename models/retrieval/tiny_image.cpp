#include "models/retrieval/tiny_image.hpp"

#include "models/pose_regression/hand_centroid.hpp"

#include <algorithm>
#include <cmath>

namespace hf::retrieval {

std::optional<NormalisedQuery> normalise_hand(const datasets::Frame& frame, std::span<const std::uint8_t> mask,
                                              const TinyImageSettings& s) {
  const pose_regression::HandCentroid c = pose_regression::hand_centroid(frame, mask);
  if (!c.valid || c.pixel_count < static_cast<std::size_t>(s.min_hand_px) || c.xyz_mm.z() <= 0) return std::nullopt;
  NormalisedQuery q;
  q.centre_mm = c.xyz_mm;
  const Eigen::Vector3d uvd = frame.camera.xyz_to_uvd(c.xyz_mm);
  const double z0 = c.xyz_mm.z();
  const double su = s.box_mm * frame.camera.fx_px / (kTinySide * z0), sv = s.box_mm * frame.camera.fy_px / (kTinySide * z0);
  const double half_mm = s.box_mm / 2;
  const int W = frame.depth.width(), H = frame.depth.height();
  for (int j = 0; j < kTinySide; ++j)
    for (int i = 0; i < kTinySide; ++i) {
      const int u = static_cast<int>(std::floor(uvd.x() + (i + 0.5 - kTinySide / 2) * su));
      const int v = static_cast<int>(std::floor(uvd.y() + (j + 0.5 - kTinySide / 2) * sv));
      std::uint8_t value = kTinyBackground;
      if (u >= 0 && v >= 0 && u < W && v < H && mask[static_cast<std::size_t>(v) * W + u] && frame.depth.valid(u, v)) {
        const double r = std::clamp((frame.depth.depth_mm(u, v) - z0) / half_mm, -1.0, 1.0);
        value = static_cast<std::uint8_t>(std::lround((r + 1) / 2 * 254));
      }
      q.tiny[static_cast<std::size_t>(j) * kTinySide + i] = value;
    }
  q.edges = tiny_edges(q.tiny, s);
  return q;
}

EdgeImage tiny_edges(const TinyImage& t, const TinyImageSettings& s) {
  const int step = std::max(1, static_cast<int>(std::lround(s.edge_step_mm / s.box_mm * 254)));
  EdgeImage e{};
  for (int j = 0; j < kTinySide; ++j)
    for (int i = 0; i < kTinySide; ++i) {
      const int k = j * kTinySide + i;
      if (t[k] == kTinyBackground) continue;
      bool edge = false;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int n = 0; n < 4 && !edge; ++n) {
        const int a = i + du[n], b = j + dv[n];
        if (a < 0 || b < 0 || a >= kTinySide || b >= kTinySide) { edge = true; break; }
        const std::uint8_t o = t[b * kTinySide + a];
        edge = o == kTinyBackground || std::abs(static_cast<int>(o) - static_cast<int>(t[k])) > step;
      }
      e[k] = edge ? 1 : 0;
    }
  return e;
}

void pack_edges(const EdgeImage& edges, std::uint8_t* out) {
  std::fill(out, out + kPackedEdgeBytes, std::uint8_t{0});
  for (int k = 0; k < kTinyPixels; ++k)
    if (edges[k]) out[k / 8] = static_cast<std::uint8_t>(out[k / 8] | (1u << (k % 8)));
}

EdgeImage unpack_edges(const std::uint8_t* packed) {
  EdgeImage e{};
  for (int k = 0; k < kTinyPixels; ++k) e[k] = (packed[k / 8] >> (k % 8)) & 1u;
  return e;
}

}  // namespace hf::retrieval
