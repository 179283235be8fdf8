#include "models/forest/hand_parts/part_joint_regressor.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/hand_parts.hpp"

#include <Eigen/Dense>

namespace hf::forest {

PartJointRegressor PartJointRegressor::skeleton_prior() {
  PartJointRegressor r;
  const int palm = datasets::part_id(datasets::HandPart::kPalm), forearm = datasets::part_id(datasets::HandPart::kForearm);
  r.part_a[datasets::canonical::kWrist] = palm, r.part_b[datasets::canonical::kWrist] = forearm, r.t[datasets::canonical::kWrist] = 0.5;
  for (int d = 0; d < datasets::canonical::kFingerCount; ++d) {
    const int p0 = datasets::part_id(datasets::digit_part(d, 0)), p1 = datasets::part_id(datasets::digit_part(d, 1)), p2 = datasets::part_id(datasets::digit_part(d, 2));
    // level 0 (MCP; thumb CMC) lies before segment 0; levels 1, 2 between segments; tip beyond segment 2.
    const int a[4] = {p0, p0, p1, p2}, b[4] = {p1, p1, p2, p1};
    const double t[4] = {-0.5, 0.5, 0.5, -0.5};
    for (int l = 0; l < 4; ++l) {
      const int j = datasets::canonical::finger_joint(d, l);
      r.part_a[j] = a[l], r.part_b[j] = b[l], r.t[j] = t[l];
    }
  }
  return r;
}

void PartJointRegressor::fit(const std::vector<PartCentres>& centres, const std::vector<datasets::JointPositions>& joints) {
  std::uint64_t frames_used = 0;
  for (int j = 0; j < kJoints; ++j) {
    // Normal equations of min sum |j - m_a - t d - zeta e_z|^2 over (t, zeta).
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    std::uint64_t n = 0;
    for (std::size_t f = 0; f < centres.size(); ++f) {
      const auto& c = centres[f];
      if (!c.valid[part_a[j]] || !c.valid[part_b[j]] || joints[f].size() <= j || !joints[f].valid[j]) continue;
      const Eigen::Vector3d ma = c.xyz_mm.col(part_a[j]), d = c.xyz_mm.col(part_b[j]) - ma;
      const Eigen::Vector3d y = joints[f].xyz_mm.col(j) - ma;
      A(0, 0) += d.squaredNorm(), A(0, 1) += d.z(), A(1, 1) += 1.0;
      rhs(0) += d.dot(y), rhs(1) += y.z();
      ++n;
    }
    A(1, 0) = A(0, 1);
    if (n < 3 || std::abs(A.determinant()) < 1e-9) continue;
    const Eigen::Vector2d x = A.ldlt().solve(rhs);
    t[j] = x(0), zeta_mm[j] = x(1);
    frames_used = std::max(frames_used, n);
  }
  fitted_frames = frames_used;
}

datasets::JointPositions PartJointRegressor::apply(const PartCentres& c) const {
  datasets::JointPositions out(kJoints);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  int parts = 0;
  for (int p = 0; p < datasets::kLabelledPartCount; ++p)
    if (c.valid[p]) centre += c.xyz_mm.col(p), ++parts;
  if (parts == 0) return out;
  centre /= parts;
  for (int j = 0; j < kJoints; ++j) {
    const bool a = c.valid[part_a[j]], b = c.valid[part_b[j]];
    Eigen::Vector3d p = a ? Eigen::Vector3d(c.xyz_mm.col(part_a[j])) : b ? Eigen::Vector3d(c.xyz_mm.col(part_b[j])) : centre;
    if (a && b) p += t[j] * (c.xyz_mm.col(part_b[j]) - p);
    p.z() += zeta_mm[j];
    out.set(j, p);
  }
  return out;
}

}  // namespace hf::forest
