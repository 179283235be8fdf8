#include "models/hand/capsule_body.hpp"

#include <algorithm>

namespace hf::hand {

namespace {
double median(std::vector<double> v, double fallback) {
  if (v.empty()) return fallback;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}
}  // namespace

CapsuleHandModel build_capsule_model(const HandKinematics& kin) {
  const HandRig& rig = kin.rig();
  const SkinnedMesh& m = rig.mesh;
  CapsuleHandModel model;
  for (int d = 0; d < 5; ++d)
    for (int s = 0; s < 3; ++s) {
      // Thumb segments start at rig levels 0..2, finger segments at 1..3.
      const int j = rig::joint(d, d == 0 ? s : s + 1);
      const int c = rig::joint(d, (d == 0 ? s : s + 1) + 1);
      Capsule& cap = model.capsules[3 * d + s];
      cap.rig_joint = j;
      cap.part = datasets::digit_part(d, s);
      const Eigen::Isometry3d inv = rig.joints[j].bind_world.inverse();
      cap.a_local_mm = Eigen::Vector3d::Zero();
      cap.b_local_mm = inv * rig.bind_position_mm(c);
      const Eigen::Vector3d axis = cap.b_local_mm.normalized();
      const double len = cap.b_local_mm.norm();
      std::vector<double> near, far;
      for (int v = 0; v < rig.hand_vertex_count; ++v) {
        if (m.bone[v][0] != j) continue;
        const Eigen::Vector3d p = inv * m.vertices_mm.col(v);
        const double t = p.dot(axis);
        if (t < 0 || t > len) continue;
        const double r = (p - t * axis).norm();
        (t < 0.5 * len ? near : far).push_back(r);
      }
      cap.radius_a_mm = median(near, 8.0);
      cap.radius_b_mm = median(far, cap.radius_a_mm);
    }
  const Eigen::Isometry3d inv = rig.joints[rig::kWrist].bind_world.inverse();
  std::array<std::vector<double>, 3> coord;
  for (int v = 0; v < rig.hand_vertex_count; ++v) {
    if (part_of_rig_joint(m.bone[v][0]) != datasets::HandPart::kPalm) continue;
    const Eigen::Vector3d p = inv * m.vertices_mm.col(v);
    for (int k = 0; k < 3; ++k) coord[k].push_back(p[k]);
  }
  Eigen::Vector3d lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = percentile(coord[k], 0.02);
    hi[k] = percentile(coord[k], 0.98);
  }
  model.palm.box_local.translation() = 0.5 * (lo + hi);
  model.palm.half_extent_mm = 0.5 * (hi - lo);
  return model;
}

std::array<CapsuleHandModel::PosedCapsule, 15> CapsuleHandModel::posed(const RigTransforms& world) const {
  std::array<PosedCapsule, 15> out;
  for (int i = 0; i < 15; ++i) {
    const Capsule& c = capsules[i];
    const Eigen::Affine3d& g = world[c.rig_joint];
    // A global scale scales radii too.
    const double s = std::cbrt(std::abs(g.linear().determinant()));
    out[i] = {c.part, g * c.a_local_mm, g * c.b_local_mm, c.radius_a_mm * s, c.radius_b_mm * s};
  }
  return out;
}

}  // namespace hf::hand
