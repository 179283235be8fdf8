#include "models/hand/hand_pose.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>

namespace hf::hand {

const std::array<DofInfo, kArticulationDofs>& articulation_dofs() {
  using K = DofKind;
  static const std::array<DofInfo, kArticulationDofs> dofs = {{
      {"thumb_cmc_flex", rig::joint(0, 0), K::kFlexion},
      {"thumb_cmc_abd", rig::joint(0, 0), K::kAbduction},
      {"thumb_mcp_flex", rig::joint(0, 1), K::kFlexion},
      {"thumb_ip_flex", rig::joint(0, 2), K::kFlexion},
      {"index_mcp_flex", rig::joint(1, 1), K::kFlexion},
      {"index_mcp_abd", rig::joint(1, 1), K::kAbduction},
      {"index_pip_flex", rig::joint(1, 2), K::kFlexion},
      {"index_dip_flex", rig::joint(1, 3), K::kFlexion},
      {"middle_mcp_flex", rig::joint(2, 1), K::kFlexion},
      {"middle_mcp_abd", rig::joint(2, 1), K::kAbduction},
      {"middle_pip_flex", rig::joint(2, 2), K::kFlexion},
      {"middle_dip_flex", rig::joint(2, 3), K::kFlexion},
      {"ring_mcp_flex", rig::joint(3, 1), K::kFlexion},
      {"ring_mcp_abd", rig::joint(3, 1), K::kAbduction},
      {"ring_pip_flex", rig::joint(3, 2), K::kFlexion},
      {"ring_dip_flex", rig::joint(3, 3), K::kFlexion},
      {"pinky_mcp_flex", rig::joint(4, 1), K::kFlexion},
      {"pinky_mcp_abd", rig::joint(4, 1), K::kAbduction},
      {"pinky_pip_flex", rig::joint(4, 2), K::kFlexion},
      {"pinky_dip_flex", rig::joint(4, 3), K::kFlexion},
  }};
  return dofs;
}

int articulation_dof_index(std::string_view name) {
  const auto& d = articulation_dofs();
  for (int i = 0; i < kArticulationDofs; ++i)
    if (d[i].name == name) return i;
  throw core::Error(fmt::format("unknown hand DoF '{}'", name));
}

Eigen::Matrix<double, kPoseDofs, 1> HandPose::to_vector() const {
  Eigen::Matrix<double, kPoseDofs, 1> x;
  x.head<3>() = wrist_position_mm;
  x.segment<3>(3) = rotation_axis_angle;
  for (int i = 0; i < kArticulationDofs; ++i) x[kGlobalDofs + i] = angles_rad[i];
  return x;
}

void HandPose::set_from_vector(const Eigen::Matrix<double, kPoseDofs, 1>& x) {
  wrist_position_mm = x.head<3>();
  rotation_axis_angle = x.segment<3>(3);
  for (int i = 0; i < kArticulationDofs; ++i) angles_rad[i] = x[kGlobalDofs + i];
}

}  // namespace hf::hand
