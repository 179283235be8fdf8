#include "datasets/benchmark_layouts.hpp"

#include "models/hand/hand_kinematics.hpp"
#include "models/hand/joint_limits.hpp"

#include <gtest/gtest.h>
#include <numbers>

namespace hf::hand {

const HandRig& right_rig();

namespace {
const HandKinematics& kin() {
  static const HandKinematics k(std::make_shared<HandRig>(right_rig()));
  return k;
}
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

TEST(HandKinematics, RestPoseReproducesBindJoints) {
  const RigTransforms w = kin().forward(kin().rest_pose());
  for (int j = 0; j < rig::kJointCount; ++j)
    EXPECT_LE((w[j].translation() - right_rig().bind_position_mm(j)).norm(), 1e-4) << right_rig().joints[j].name;
  const datasets::JointPositions c = kin().canonical_joints(kin().rest_pose());
  EXPECT_LE((c.xyz_mm.col(datasets::canonical::kIndexTip) - right_rig().bind_position_mm(rig::tip(1))).norm(), 1e-4);
  EXPECT_LE((c.xyz_mm.col(datasets::canonical::kThumbMcp) - right_rig().bind_position_mm(rig::joint(0, 0))).norm(), 1e-4);
}

TEST(HandKinematics, RestPoseSkinningReproducesTheMesh) {
  Eigen::Matrix3Xd v, n;
  kin().skin(kin().rest_pose(), v, &n);
  EXPECT_LE((v - right_rig().mesh.vertices_mm).colwise().norm().maxCoeff(), 1e-4);
  EXPECT_LE((n - right_rig().mesh.normals).colwise().norm().maxCoeff(), 1e-6);
  // The float path used by the ray caster agrees.
  const HandPose rest = kin().rest_pose();
  RigTransforms world, skin;
  kin().forward(rest, world);
  kin().skin_matrices(rest, world, skin);
  std::vector<float> buf(4 * v.cols());
  kin().skin_into(skin, buf.data(), 4);
  for (int i = 0; i < v.cols(); i += 97) EXPECT_NEAR(buf[4 * i + 1], v(1, i), 1e-3);
}

TEST(HandKinematics, GlobalRotationIsRigid) {
  HandPose p = kin().rest_pose();
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -1.0, 0.5).normalized();
  p.rotation_axis_angle = axis * 1.1;
  p.wrist_position_mm = Eigen::Vector3d(10, -20, 450);
  Eigen::Matrix3Xd v, v0;
  kin().skin(p, v, nullptr);
  kin().skin(kin().rest_pose(), v0, nullptr);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, axis).toRotationMatrix();
  const Eigen::Vector3d w = right_rig().bind_position_mm(rig::kWrist);
  for (int i = 0; i < v.cols(); ++i) {
    const Eigen::Vector3d expected = p.wrist_position_mm + r * (v0.col(i) - w);
    ASSERT_LE((v.col(i) - expected).norm(), 1e-9) << "vertex " << i;
  }
}

TEST(HandKinematics, FlexionCurlsTowardsThePalm) {
  HandPose p = kin().rest_pose();
  const int dof = articulation_dof_index("index_pip_flex");
  const Eigen::Vector3d dorsal = right_rig().joints[rig::joint(1, 2)].bind_world.linear().col(1);
  const double before = kin().canonical_joints(p).xyz_mm.col(datasets::canonical::kIndexTip).dot(dorsal);
  p.angles_rad[dof] += 40 * kDeg;
  const datasets::JointPositions c = kin().canonical_joints(p);
  EXPECT_LT(c.xyz_mm.col(datasets::canonical::kIndexTip).dot(dorsal), before - 5.0);
  // Bone lengths are preserved.
  const datasets::JointPositions r = kin().canonical_joints(kin().rest_pose());
  EXPECT_NEAR((c.xyz_mm.col(datasets::canonical::kIndexTip) - c.xyz_mm.col(datasets::canonical::kIndexDip)).norm(),
              (r.xyz_mm.col(datasets::canonical::kIndexTip) - r.xyz_mm.col(datasets::canonical::kIndexDip)).norm(), 1e-9);
  // Joints before the PIP do not move.
  EXPECT_NEAR((c.xyz_mm.col(datasets::canonical::kIndexMcp) - r.xyz_mm.col(datasets::canonical::kIndexMcp)).norm(), 0.0, 1e-9);
}

TEST(HandKinematics, BoneScalesStretchBonesAndSkin) {
  HandPose p = kin().rest_pose();
  p.bone_length_scale[rig::tip(1)] = 1.5;  // the distal phalanx of the index
  const datasets::JointPositions c = kin().canonical_joints(p);
  const datasets::JointPositions r = kin().canonical_joints(kin().rest_pose());
  const double len = (r.xyz_mm.col(datasets::canonical::kIndexTip) - r.xyz_mm.col(datasets::canonical::kIndexDip)).norm();
  EXPECT_NEAR((c.xyz_mm.col(datasets::canonical::kIndexTip) - c.xyz_mm.col(datasets::canonical::kIndexDip)).norm(), 1.5 * len, 1e-9);
  p.global_scale = 0.8;
  const datasets::JointPositions s = kin().canonical_joints(p);
  EXPECT_NEAR((s.xyz_mm.col(datasets::canonical::kIndexTip) - s.xyz_mm.col(datasets::canonical::kIndexDip)).norm(), 0.8 * 1.5 * len, 1e-9);
  Eigen::Matrix3Xd v;
  kin().skin(p, v, nullptr);
  EXPECT_LT(v.colwise().norm().maxCoeff(), 1e4);
}

TEST(JointLimitsTest, ClampIntoAnatomicalRanges) {
  const JointLimits limits = JointLimits::anatomical();
  HandPose p;
  p.angles_rad[articulation_dof_index("index_pip_flex")] = 150 * kDeg;
  p.angles_rad[articulation_dof_index("ring_mcp_abd")] = -35 * kDeg;
  EXPECT_FALSE(limits.contains(p));
  EXPECT_EQ(limits.clamp(p), 2);
  EXPECT_TRUE(limits.contains(p));
  EXPECT_NEAR(p.angles_rad[articulation_dof_index("index_pip_flex")], 110 * kDeg, 1e-12);
  EXPECT_NEAR(p.angles_rad[articulation_dof_index("ring_mcp_abd")], -20 * kDeg, 1e-12);
  EXPECT_EQ(limits.clamp(p), 0);
}

TEST(JointLimitsTest, BindPoseIsAnatomical) {
  const JointLimits limits = JointLimits::anatomical();
  EXPECT_TRUE(limits.contains(kin().rest_pose()));
}

TEST(HandPoseTest, VectorRoundTrip) {
  HandPose p = kin().rest_pose();
  p.rotation_axis_angle = Eigen::Vector3d(0.1, 0.2, 0.3);
  p.angles_rad[5] = 0.25;
  HandPose q;
  q.set_from_vector(p.to_vector());
  EXPECT_EQ(q.to_vector(), p.to_vector());
}

}  // namespace hf::hand
