#include "labeling/hand_placement.hpp"

namespace hf::labeling {

Eigen::Vector3d bind_palm_centre_mm(const hand::HandKinematics& k) {
  const hand::HandRig& r = k.rig();
  Eigen::Vector3d mcps = Eigen::Vector3d::Zero();
  for (int d = 1; d < 5; ++d) mcps += r.bind_position_mm(hand::rig::joint(d, 1));
  return 0.5 * r.bind_position_mm(hand::rig::kWrist) + 0.125 * mcps;
}

Eigen::Matrix3d facing_camera_rotation(const hand::HandKinematics& k, const datasets::Camera& camera) {
  const hand::HandRig& r = k.rig();
  const Eigen::Vector3d wrist = r.bind_position_mm(hand::rig::kWrist);
  const Eigen::Vector3d up = (r.bind_position_mm(hand::rig::joint(2, 1)) - wrist).normalized();
  // WebXR joint frames: +Y is the back of the hand; the palm faces -Y.
  Eigen::Vector3d dorsal = r.joints[hand::rig::kWrist].bind_world.linear().col(1);
  dorsal = (dorsal - dorsal.dot(up) * up).normalized();
  Eigen::Matrix3d from, to;
  from << up, dorsal, up.cross(dorsal);
  const Eigen::Vector3d up_image(0.0, camera.y_up ? 1.0 : -1.0, 0.0), away(0.0, 0.0, 1.0);
  to << up_image, away, up_image.cross(away);
  return to * from.transpose();
}

void place_hand(const hand::HandKinematics& k, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& palm_centre_mm,
                hand::HandPose& pose) {
  const Eigen::AngleAxisd aa(rotation);
  pose.rotation_axis_angle = aa.angle() * aa.axis();
  const Eigen::Vector3d offset = bind_palm_centre_mm(k) - k.rig().bind_position_mm(hand::rig::kWrist);
  pose.wrist_position_mm = palm_centre_mm - pose.global_scale * (rotation * offset);
}

}  // namespace hf::labeling
