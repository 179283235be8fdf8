#pragma once
// Placing the bind hand in front of a camera. The asset's bind hand sits in its own space (wrist near
// (39, 56, 9) mm, fingers along -y); a camera looks along +z with y down (y up for NYU-style
// cameras). The facing rotation turns the hand so that its fingers point up in the image and its palm
// faces the camera; sampled orientations are relative to it.
#include "datasets/camera.hpp"
#include "models/hand/hand_kinematics.hpp"

#include <Eigen/Geometry>

namespace hf::labeling {

// Rotation (world from bind) that points the fingers (wrist -> middle MCP) up in the image and the
// palm normal towards the camera (-z).
Eigen::Matrix3d facing_camera_rotation(const hand::HandKinematics& kinematics, const datasets::Camera& camera);

// The palm centre of the canonical layout (datasets/benchmark_layouts.hpp): the midpoint of the
// wrist and the centroid of the four finger MCPs, in the bind pose.
Eigen::Vector3d bind_palm_centre_mm(const hand::HandKinematics& kinematics);

// Sets pose.rotation_axis_angle to `rotation` and pose.wrist_position_mm so that the palm centre lands
// at `palm_centre_mm` (camera frame) under the pose's global scale. The palm centre's offset from the
// wrist depends only on the global transform, not on the articulation.
void place_hand(const hand::HandKinematics& kinematics, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& palm_centre_mm,
                hand::HandPose& pose);

}  // namespace hf::labeling
