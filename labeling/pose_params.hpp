#pragma once
// A HandPose as the flat, named parameter vector stored in dataset packs (/pose): wrist position,
// axis-angle rotation, the 20 articulation angles under their DoF names, the global scale, and the
// length scale of each rig bone (named after the bone's distal joint).
#include "models/hand/hand_pose.hpp"

#include <span>
#include <string>
#include <vector>

namespace hf::labeling {

// wrist_x_mm, wrist_y_mm, wrist_z_mm, rotation_x_rad, rotation_y_rad, rotation_z_rad,
// <dof>_rad for the 20 DoFs, global_scale, bone_scale_<rig joint> for the 24 non-root rig joints.
const std::vector<std::string>& pose_param_names();
std::vector<double> pose_params(const hand::HandPose& pose);
// Throws hf::core::Error when the vector has the wrong length.
hand::HandPose pose_from_params(std::span<const double> params);

}  // namespace hf::labeling
