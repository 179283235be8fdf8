#pragma once
// From hand-part centres to the canonical 21 joints: the classic RDF baseline turns per-part
// modes into joints (Shotton et al. 2011, Sec. 3: modes pushed back by a learned depth offset).
// Here a part is a bone segment (datasets/hand_parts.hpp), so each joint lies on the line
// through two neighbouring part centres, pushed back along the viewing axis:
//   joint_j = m_a + t_j (m_b - m_a) + zeta_j e_z
// with (a, b) fixed by the skeleton and (t_j, zeta_j) fitted by least squares on training frames.
#include "datasets/hand_parts.hpp"
#include "datasets/joint_layout.hpp"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace hf::forest {

// One centre per labelled part (palm, 15 digit segments, forearm), xyz mm, with validity.
struct PartCentres {
  Eigen::Matrix<double, 3, datasets::kLabelledPartCount> xyz_mm = Eigen::Matrix<double, 3, datasets::kLabelledPartCount>::Zero();
  std::array<std::uint8_t, datasets::kLabelledPartCount> valid{};
};

struct PartJointRegressor {
  static constexpr int kJoints = 21;
  std::array<int, kJoints> part_a{}, part_b{};
  std::array<double, kJoints> t{}, zeta_mm{};
  std::uint64_t fitted_frames = 0;  // 0: the skeleton-based initial guess

  // The (a, b) pairs of the skeleton with t = 0.5 (between two segment centres) or -0.5 (beyond a
  // segment end) and zeta = 0.
  static PartJointRegressor skeleton_prior();
  // Least-squares fit of (t_j, zeta_j) on frames where parts a, b and joint j are all valid;
  // joints with fewer than 3 such frames keep the prior.
  void fit(const std::vector<PartCentres>& centres, const std::vector<datasets::JointPositions>& canonical_joints);
  // Canonical joints. A missing part falls back to the other one (m + zeta e_z), two missing parts
  // to the centre of the parts found (a crude guess, but every joint gets a prediction for
  // scoring); with no part at all every joint is invalid.
  datasets::JointPositions apply(const PartCentres& centres) const;
};

}  // namespace hf::forest
