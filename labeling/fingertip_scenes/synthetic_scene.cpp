#include "labeling/fingertip_scenes/synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hf::labeling {

void DepthScene::add_plane(const Eigen::Vector3d& point_mm, const Eigen::Vector3d& normal) {
  primitives_.push_back({Primitive::kPlane, point_mm, normal.normalized()});
}
void DepthScene::add_sphere(const Eigen::Vector3d& center_mm, double radius_mm) {
  primitives_.push_back({Primitive::kSphere, center_mm, Eigen::Vector3d(radius_mm, 0, 0)});
}
void DepthScene::add_capsule(const Eigen::Vector3d& a_mm, const Eigen::Vector3d& b_mm, double radius_mm) {
  const double len = (b_mm - a_mm).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.25 * radius_mm))));
  for (int i = 0; i <= steps; ++i) add_sphere(a_mm + (b_mm - a_mm) * (static_cast<double>(i) / steps), radius_mm);
}
void DepthScene::add_ellipsoid(const Eigen::Vector3d& center_mm, const Eigen::Matrix3d& rotation,
                               const Eigen::Vector3d& radii_mm) {
  primitives_.push_back({Primitive::kEllipsoid, center_mm, radii_mm, rotation});
}
void DepthScene::add_box(const Eigen::Vector3d& min_mm, const Eigen::Vector3d& max_mm) {
  primitives_.push_back({Primitive::kBox, min_mm, max_mm});
}

datasets::DepthImage DepthScene::render() const {
  const int w = camera_.width_px, h = camera_.height_px;
  std::vector<double> z(static_cast<std::size_t>(w) * h, std::numeric_limits<double>::infinity());
  // Ray through pixel (u, v): t * d with d.z = 1, so the ray parameter is the depth.
  auto ray = [&](int u, int v) { return camera_.ray_direction(u, v); };
  auto write = [&](int u, int v, double t) {
    double& cell = z[static_cast<std::size_t>(v) * w + u];
    if (t > 0 && t < cell) cell = t;
  };
  for (const Primitive& p : primitives_) {
    if (p.kind == Primitive::kSphere || p.kind == Primitive::kEllipsoid) {
      // Bounding rectangle of the projected bounding sphere, to skip most pixels.
      const double r = p.kind == Primitive::kSphere ? p.b.x() : p.b.maxCoeff();
      if (p.a.z() - r <= 1) continue;
      const Eigen::Vector3d c = camera_.xyz_to_uvd(p.a);
      const double rp_u = r * camera_.fx_px / (p.a.z() - r) + 2, rp_v = r * camera_.fy_px / (p.a.z() - r) + 2;
      const int u0 = std::max(0, static_cast<int>(c.x() - rp_u)), u1 = std::min(w - 1, static_cast<int>(c.x() + rp_u));
      const int v0 = std::max(0, static_cast<int>(c.y() - rp_v)), v1 = std::min(h - 1, static_cast<int>(c.y() + rp_v));
      for (int v = v0; v <= v1; ++v)
        for (int u = u0; u <= u1; ++u) {
          Eigen::Vector3d d = ray(u, v), o = -p.a;
          if (p.kind == Primitive::kEllipsoid) {
            // Into the unit-sphere frame of the ellipsoid.
            d = (p.rotation.transpose() * d).cwiseQuotient(p.b);
            o = (p.rotation.transpose() * o).cwiseQuotient(p.b);
          }
          const double rr = p.kind == Primitive::kSphere ? r * r : 1.0;
          const double qa = d.dot(d), qb = 2 * o.dot(d), qc = o.dot(o) - rr;
          const double disc = qb * qb - 4 * qa * qc;
          if (disc < 0) continue;
          write(u, v, (-qb - std::sqrt(disc)) / (2 * qa));
        }
      continue;
    }
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const Eigen::Vector3d d = ray(u, v);
        if (p.kind == Primitive::kPlane) {
          const double den = p.b.dot(d);
          if (std::abs(den) < 1e-9) continue;
          write(u, v, p.b.dot(p.a) / den);
        } else {  // box: slab test
          double t0 = 0, t1 = std::numeric_limits<double>::infinity();
          bool hit = true;
          for (int k = 0; k < 3 && hit; ++k) {
            if (std::abs(d[k]) < 1e-12) {
              hit = 0 >= p.a[k] && 0 <= p.b[k];
              continue;
            }
            double ta = p.a[k] / d[k], tb = p.b[k] / d[k];
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            hit = t0 <= t1;
          }
          if (hit) write(u, v, t0);
        }
      }
  }
  datasets::DepthImage out(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double t = z[static_cast<std::size_t>(v) * w + u];
      if (std::isfinite(t) && t <= max_depth_mm_) out.set(u, v, static_cast<float>(t));
    }
  return out;
}

}  // namespace hf::labeling
