#include "labeling/pose_params.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>

namespace hf::labeling {

const std::vector<std::string>& pose_param_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"wrist_x_mm", "wrist_y_mm", "wrist_z_mm", "rotation_x_rad", "rotation_y_rad", "rotation_z_rad"};
    for (const auto& d : hand::articulation_dofs()) n.push_back(std::string(d.name) + "_rad");
    n.push_back("global_scale");
    for (int j = 1; j < hand::rig::kJointCount; ++j) n.push_back(std::string("bone_scale_") + hand::rig::kJointNames[j]);
    return n;
  }();
  return names;
}

std::vector<double> pose_params(const hand::HandPose& p) {
  std::vector<double> out;
  out.reserve(pose_param_names().size());
  for (int k = 0; k < 3; ++k) out.push_back(p.wrist_position_mm[k]);
  for (int k = 0; k < 3; ++k) out.push_back(p.rotation_axis_angle[k]);
  for (double a : p.angles_rad) out.push_back(a);
  out.push_back(p.global_scale);
  for (int j = 1; j < hand::rig::kJointCount; ++j) out.push_back(p.bone_length_scale[j]);
  return out;
}

hand::HandPose pose_from_params(std::span<const double> x) {
  if (x.size() != pose_param_names().size())
    throw core::Error(fmt::format("pose parameters: {} values, expected {}", x.size(), pose_param_names().size()));
  hand::HandPose p;
  std::size_t i = 0;
  for (int k = 0; k < 3; ++k) p.wrist_position_mm[k] = x[i++];
  for (int k = 0; k < 3; ++k) p.rotation_axis_angle[k] = x[i++];
  for (double& a : p.angles_rad) a = x[i++];
  p.global_scale = x[i++];
  for (int j = 1; j < hand::rig::kJointCount; ++j) p.bone_length_scale[j] = x[i++];
  return p;
}

}  // namespace hf::labeling
