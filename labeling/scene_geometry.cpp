#include "labeling/scene_geometry.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace hf::labeling {

namespace {
constexpr double kRad = std::numbers::pi / 180.0;

// Writes a scene hit at pixel (u, v) when it is nearer than what the pixel holds.
void merge(RenderedFrame& f, int u, int v, float z, const Eigen::Vector3f& normal) {
  if (!(z > 0)) return;
  if (f.depth.valid(u, v) && f.depth.depth_mm(u, v) <= z) return;
  const std::size_t k = static_cast<std::size_t>(v) * f.depth.width() + u;
  f.depth.set(u, v, z);
  f.parts.labels[k] = datasets::kBackgroundLabel;
  if (!f.triangle_ids.empty()) f.triangle_ids[k] = -1;
  if (!f.normals.empty()) {
    PixelBox& b = f.normals_box;  // keeps "normals are 0 outside normals_box" true
    if (b.empty()) b = {u, v, u + 1, v + 1};
    b = {std::min(b.u0, u), std::min(b.v0, v), std::max(b.u1, u + 1), std::max(b.v1, v + 1)};
    f.normals[3 * k] = normal.x();
    f.normals[3 * k + 1] = normal.y();
    f.normals[3 * k + 2] = normal.z();
  }
}
}  // namespace

nlohmann::json SceneSettings::to_json() const {
  return {{"plane", plane},
          {"plane_probability", plane_probability},
          {"table_tilt_deg", table_tilt_deg},
          {"wall_tilt_deg", wall_tilt_deg},
          {"plane_gap_mm", plane_gap_mm},
          {"distractor_count", distractor_count},
          {"distractor_radius_min_mm", distractor_radius_min_mm},
          {"distractor_radius_max_mm", distractor_radius_max_mm},
          {"distractor_depth_min_mm", distractor_depth_min_mm},
          {"distractor_depth_max_mm", distractor_depth_max_mm}};
}

void SceneSettings::validate() const {
  if (plane != "none" && plane != "table" && plane != "wall")
    throw core::Error(fmt::format("scene: unknown plane '{}' (known: none, table, wall)", plane));
  if (!(plane_probability >= 0 && plane_probability <= 1)) throw core::Error("scene: plane_probability must lie in [0, 1]");
  if (distractor_count < 0 || distractor_count > 64) throw core::Error("scene: distractor_count must lie in [0, 64]");
  if (distractor_radius_min_mm <= 0 || distractor_radius_max_mm < distractor_radius_min_mm)
    throw core::Error("scene: distractor radii must satisfy 0 < min <= max");
  if (distractor_depth_min_mm <= 0 || distractor_depth_max_mm < distractor_depth_min_mm)
    throw core::Error("scene: distractor depths must satisfy 0 < min <= max");
}

void add_scene_geometry(const SceneSettings& s, const datasets::Camera& c, const HandRenderer& r, core::FrameRandomStream& rng, RenderedFrame& f) {
  const int w = c.width_px, h = c.height_px;
  if (s.plane != "none" && rng.bernoulli(s.plane_probability)) {
    // Plane n . x = offset with n pointing from the plane towards the camera side of the hand.
    const double ysign = c.y_up ? 1.0 : -1.0;  // "up" in the camera frame
    Eigen::Vector3d n;
    if (s.plane == "table") {
      n = Eigen::Vector3d(0, ysign, 0) * std::cos(s.table_tilt_deg * kRad) + Eigen::Vector3d(0, 0, -1) * std::sin(s.table_tilt_deg * kRad);
    } else {
      n = Eigen::Vector3d(0, 0, -1) * std::cos(s.wall_tilt_deg * kRad) + Eigen::Vector3d(0, ysign, 0) * std::sin(s.wall_tilt_deg * kRad);
    }
    n.normalize();
    double lowest = std::numeric_limits<double>::max();
    for (int v = 0; v < r.scene().vertex_count(); ++v) lowest = std::min(lowest, n.dot(r.vertex(v).cast<double>()));
    const double offset = lowest - s.plane_gap_mm;
    const Eigen::Vector3f nf = n.cast<float>();
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const Eigen::Vector3d d = c.ray_direction(u, v);  // z = 1: t is the depth
        const double denom = n.dot(d);
        if (std::abs(denom) < 1e-9) continue;
        merge(f, u, v, static_cast<float>(offset / denom), nf);
      }
  }
  for (int i = 0; i < s.distractor_count; ++i) {
    const double radius = rng.uniform(s.distractor_radius_min_mm, s.distractor_radius_max_mm);
    const double z = rng.uniform(s.distractor_depth_min_mm, s.distractor_depth_max_mm);
    const Eigen::Vector3d centre = c.uvd_to_xyz(Eigen::Vector3d(rng.uniform(0, w), rng.uniform(0, h), z));
    const Eigen::Vector3d uvd = c.xyz_to_uvd(centre);
    const int reach = static_cast<int>(std::ceil(1.5 * radius * std::max(c.fx_px, c.fy_px) / std::max(1.0, z - radius)));
    for (int v = std::max(0, static_cast<int>(uvd.y()) - reach); v < std::min(h, static_cast<int>(uvd.y()) + reach + 1); ++v)
      for (int u = std::max(0, static_cast<int>(uvd.x()) - reach); u < std::min(w, static_cast<int>(uvd.x()) + reach + 1); ++u) {
        // |t d - centre|^2 = radius^2, nearest root.
        const Eigen::Vector3d d = c.ray_direction(u, v);
        const double a = d.squaredNorm(), b = d.dot(centre), cc = centre.squaredNorm() - radius * radius;
        const double disc = b * b - a * cc;
        if (disc < 0) continue;
        const double t = (b - std::sqrt(disc)) / a;
        if (t <= 0) continue;
        merge(f, u, v, static_cast<float>(t), ((t * d - centre) / radius).cast<float>());
      }
  }
}

}  // namespace hf::labeling
