// Camera-facing point targets (body_shape.hpp) and the forced failure of the recovery experiment
// (forced_failure.hpp): known targets, a rigid turn that keeps the skeleton, ranges refused.
#include "models/cdo/body_shape.hpp"
#include "models/cdo/cdo_settings.hpp"
#include "models/cdo/forced_failure.hpp"

#include "cdo_test_hand.hpp"
#include "datasets/core/error.hpp"

#include <gtest/gtest.h>

namespace hf::cdo {
namespace {

TEST(VisibleSurface, APointBehindTheAxisTargetsTheCameraFacingSide) {
  // Axis along x at depth 300 mm, radius 10: the camera-facing side is z = 290.
  const WorldCapsule c{{-20, 0, 300}, {20, 0, 300}, 10, 10};
  const Eigen::Vector3d behind(0, 0, 303);  // inside, 3 mm behind the axis
  EXPECT_TRUE(closest_surface_point(c, behind).isApprox(Eigen::Vector3d(0, 0, 310), 1e-9));          // the far side
  EXPECT_TRUE(closest_visible_surface_point(c, behind).isApprox(Eigen::Vector3d(0, 0, 290), 1e-9));  // the near side
  for (const Eigen::Vector3d& front : {Eigen::Vector3d(0, 0, 296), Eigen::Vector3d(5, 4, 285), Eigen::Vector3d(30, 0, 298)})
    EXPECT_TRUE(closest_visible_surface_point(c, front).isApprox(closest_surface_point(c, front), 1e-12));
}

TEST(VisibleSurface, TheBoxTargetsItsCameraFacingFace) {
  RigidBody body = RigidBody::at_rest(box_mass(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), {40, 45, 10}, 1.1e-3),
                                      {0, 0, 400}, Eigen::Quaterniond::Identity());
  const BoxShape box{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), {40, 45, 10}};
  const Eigen::Vector3d behind(5, 5, 403);  // inside, behind the mid-plane: the nearest face is the far one
  EXPECT_NEAR(closest_surface_point(box, body, behind).z(), 410, 1e-9);
  EXPECT_NEAR(closest_visible_surface_point(box, body, behind).z(), 390, 1e-9);
  const Eigen::Vector3d front(5, 5, 395);
  EXPECT_TRUE(closest_visible_surface_point(box, body, front).isApprox(closest_surface_point(box, body, front), 1e-12));
}

TEST(ForcedFailure, TurnsTheWholeHandRigidlyAboutTheViewAxisThroughTheWrist) {
  const testing::TestHand& t = testing::test_hand();
  hand::HandPose pose = t.rest();
  pose.wrist_position_mm = {10, -20, 400};
  HandBodies hand = t.bodies_at(pose);
  hand.bodies[3].velocity_mm_per_s = {100, 0, 0};
  const HandBodies turned = turned_about_view_axis(hand, 90);
  const datasets::JointPositions before = hand.canonical_joints(), after = turned.canonical_joints();
  const Eigen::Vector3d pivot = hand.bodies[0].frame_origin_mm();
  const Eigen::Matrix3d r = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int j = 0; j < before.size(); ++j)
    EXPECT_LT((after.xyz_mm.col(j) - (pivot + r * (before.xyz_mm.col(j) - pivot))).norm(), 1e-9) << j;
  EXPECT_GT(testing::mean_joint_error_mm(before, after), 30);  // a wrong pose indeed
  for (const RigidBody& b : turned.bodies) EXPECT_EQ(b.velocity_mm_per_s.norm() + b.angular_velocity_rad_per_s.norm(), 0);
  // The articulation is the hand's own: only the global pose is wrong.
  const auto a = hand.articulation_angles_rad(), b = turned.articulation_angles_rad();
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-9) << k;
  EXPECT_THROW(turned_about_view_axis(hand, 181), core::Error);
  EXPECT_THROW(turned_about_view_axis(HandBodies{}, 10), core::Error);
}

TEST(CdoSettings, TrackerFilesWithoutVisibleSurfaceKeepTheClosestPoint) {
  CdoSettings s;
  s.solver.point_visible_surface = true;
  nlohmann::json j = s.to_json();
  EXPECT_TRUE(CdoSettings::from_json(j, "new").solver.point_visible_surface);
  j["solver"].erase("point_visible_surface");  // a tracker file written before the setting
  EXPECT_FALSE(CdoSettings::from_json(j, "old").solver.point_visible_surface);
}

}  // namespace
}  // namespace hf::cdo
