#include "models/rer/depth_features.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hf::rer {

Eigen::Matrix2Xf draw_offsets(const FeatureSettings& s, int joints) {
  const int f = s.features_per_joint;
  Eigen::Matrix2Xf out(2, static_cast<Eigen::Index>(joints) * f);
  for (int j = 0; j < joints; ++j)
    for (int k = 0; k < f; ++k) {
      core::RandomStream r = core::RandomStream::derive(s.seed, static_cast<std::uint64_t>(j), kOffsetsPurpose,
                                                         static_cast<std::uint64_t>(k));
      // Uniform in the disc: radius r·sqrt(U), angle 2πV.
      const double rho = s.radius_mm * std::sqrt(r.uniform());
      const double angle = 2 * std::numbers::pi * r.uniform();
      out.col(static_cast<Eigen::Index>(j) * f + k) = Eigen::Vector2f(static_cast<float>(rho * std::cos(angle)), static_cast<float>(rho * std::sin(angle)));
    }
  return out;
}

void read_features(const datasets::Frame& frame, const Eigen::Matrix3Xd& joints_mm, const Eigen::Matrix2Xf& offsets_mm,
                   double depth_range_mm, float* out) {
  const auto joints = static_cast<int>(joints_mm.cols());
  const Eigen::Index per_joint = offsets_mm.cols() / joints;
  const float range = static_cast<float>(depth_range_mm);
  const datasets::Camera& cam = frame.camera;
  const datasets::DepthImage& depth = frame.depth;
  for (int j = 0; j < joints; ++j) {
    float* o = out + j * per_joint;
    const Eigen::Vector3d x = joints_mm.col(j);
    const Eigen::Vector3d uvd = x.allFinite() ? cam.xyz_to_uvd(x) : Eigen::Vector3d(0, 0, -1);
    const double z = uvd.z();
    if (!(z > 0)) {
      std::fill(o, o + per_joint, range);
      continue;
    }
    // Metric offset → pixels at the joint's depth (Eq. 7's normalisation by z_j). A y-up camera's
    // image v grows downwards all the same; the offsets are symmetric, so the sign does not matter.
    const float sx = static_cast<float>(cam.fx_px / z), sy = static_cast<float>(cam.fy_px / z);
    const float u0 = static_cast<float>(uvd.x()), v0 = static_cast<float>(uvd.y()), zf = static_cast<float>(z);
    for (Eigen::Index k = 0; k < per_joint; ++k) {
      const Eigen::Index c = j * per_joint + k;
      const int u = static_cast<int>(std::floor(u0 + offsets_mm(0, c) * sx + 0.5f));
      const int v = static_cast<int>(std::floor(v0 + offsets_mm(1, c) * sy + 0.5f));
      float d = range;
      if (u >= 0 && v >= 0 && u < depth.width() && v < depth.height() && depth.valid(u, v))
        d = std::clamp(depth.depth_mm(u, v) - zf, -range, range);
      o[k] = d;
    }
  }
}

}  // namespace hf::rer
