#include "labeling/part_labeler.hpp"

#include "datasets/core/error.hpp"
#include "labeling/bone_segments.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hf::labeling {

nlohmann::json PartLabelSettings::to_json() const {
  return {{"agreement_tolerance_mm", agreement_tolerance_mm},
          {"hand_region_mm", hand_region_mm},
          {"packet_width", static_cast<int>(packet_width)}};
}

LabelStats& LabelStats::operator+=(const LabelStats& o) {
  valid += o.valid;
  background += o.background;
  agree += o.agree;
  measured_behind += o.measured_behind;
  measured_front += o.measured_front;
  missed_hand += o.missed_hand;
  return *this;
}

LabelResult label_by_ray_casting(const HandRenderer& r, const datasets::DepthImage& depth, const datasets::Camera& c,
                                 const PartLabelSettings& s) {
  if (depth.width() != c.width_px || depth.height() != c.height_px)
    throw core::Error(fmt::format("ray-cast labelling: depth image {}x{} does not match camera '{}' ({}x{})", depth.width(),
                            depth.height(), c.name, c.width_px, c.height_px));
  const int w = c.width_px, h = c.height_px;
  LabelResult out;
  out.parts.width_px = w;
  out.parts.height_px = h;
  out.parts.labels.assign(static_cast<std::size_t>(w) * h, datasets::kBackgroundLabel);
  out.outcome.assign(out.parts.labels.size(), PixelOutcome::kInvalid);

  const std::vector<BoneSegment> segments = bone_segments(r.rig(), r.joint_transforms());
  const auto [z_near, z_far] = r.depth_range_mm();
  const float region = static_cast<float>(s.hand_region_mm), tol = static_cast<float>(s.agreement_tolerance_mm);
  const int margin = static_cast<int>(std::ceil(s.hand_region_mm * std::max(c.fx_px, c.fy_px) / std::max(50.0f, z_near - region)));
  const PixelBox box = r.projected_box(c, margin);
  const auto& tri_part = r.rig().mesh.triangle_part;
  LabelStats stats;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (!depth.valid(u, v)) continue;
      ++stats.valid;
      if (u < box.u0 || u >= box.u1 || v < box.v0 || v >= box.v1) {
        out.outcome[static_cast<std::size_t>(v) * w + u] = PixelOutcome::kBackground;
        ++stats.background;
      }
    }
  const int block_rows = (box.v1 - box.v0 + 3) / 4;
  std::size_t rays = 0;
  // Per-thread partial counts merged at the end keep the figures independent of the schedule.
  std::vector<LabelStats> partial(static_cast<std::size_t>(std::max(0, block_rows)));
#pragma omp parallel for schedule(dynamic, 2) reduction(+ : rays)
  for (int br = 0; br < block_rows; ++br) {
    RayPacket p;
    LabelStats& st = partial[br];
    const int v0 = box.v0 + 4 * br;
    for (int u0 = box.u0; u0 < box.u1; u0 += 4) {
      fill_block_packet(c, box, u0, v0, std::numeric_limits<float>::infinity(), p);
      int active = 0;
      for (int i = 0; i < RayPacket::kLanes; ++i) {
        const int u = u0 + i % 4, v = v0 + i / 4;
        if (p.active[i] && !depth.valid(u, v)) p.active[i] = 0;
        active += p.active[i];
      }
      if (active == 0) continue;
      rays += active;
      r.trace(p, s.packet_width);
      for (int i = 0; i < RayPacket::kLanes; ++i) {
        if (!p.active[i]) continue;
        const int u = u0 + i % 4, v = v0 + i / 4;
        const std::size_t k = static_cast<std::size_t>(v) * w + u;
        const float z = depth.depth_mm(u, v);
        PixelOutcome o;
        if (p.triangle[i] >= 0) {
          if (std::abs(p.t[i] - z) <= tol) {
            o = PixelOutcome::kAgree;
            out.parts.labels[k] = tri_part[p.triangle[i]];
          } else {
            o = p.t[i] < z ? PixelOutcome::kMeasuredBehind : PixelOutcome::kMeasuredFront;
          }
        } else if (z < z_near - region || z > z_far + region) {
          o = PixelOutcome::kBackground;
        } else {
          const Eigen::Vector3d x = c.uvd_to_xyz(Eigen::Vector3d(u, v, z));
          o = nearest_segment(segments, x).second <= s.hand_region_mm ? PixelOutcome::kMissedHand : PixelOutcome::kBackground;
        }
        if (o != PixelOutcome::kAgree && o != PixelOutcome::kBackground) out.parts.labels[k] = datasets::kUnlabelledLabel;
        out.outcome[k] = o;
        switch (o) {
          case PixelOutcome::kAgree: ++st.agree; break;
          case PixelOutcome::kMeasuredBehind: ++st.measured_behind; break;
          case PixelOutcome::kMeasuredFront: ++st.measured_front; break;
          case PixelOutcome::kMissedHand: ++st.missed_hand; break;
          default: ++st.background; break;
        }
      }
    }
  }
  for (const LabelStats& st : partial) {
    stats.agree += st.agree;
    stats.measured_behind += st.measured_behind;
    stats.measured_front += st.measured_front;
    stats.missed_hand += st.missed_hand;
    stats.background += st.background;
  }
  out.stats = stats;
  out.rays_cast = rays;
  return out;
}

}  // namespace hf::labeling
