// The golden energy (Eq. 1) on a clean synthetic frame: the ground-truth pose renders the observed
// depth exactly, so its energy is 0 and every perturbed pose pays more, the more it is perturbed.
#include "eval/predict/hso_golden_energy.hpp"
#include "synthetic_hands.hpp"

#include <gtest/gtest.h>

namespace hf::predict {
namespace {

TEST(HsoGoldenEnergy, TruePoseIsTheMinimumAmongPerturbedPoses) {
  const hso::testing::SyntheticHands hands(1, 3);
  const hand::HandPose truth = *hands.poses()[0];
  // The clean frame: the pose rendered without noise or scene, the hand's pixels as the silhouette.
  labeling::HandRenderer renderer(hands.kinematics());
  renderer.set_pose(truth);
  datasets::Frame f;
  f.camera = hands.camera();
  f.depth = renderer.render(f.camera).depth;
  std::vector<std::uint8_t> silhouette(f.depth.valid_mask().begin(), f.depth.valid_mask().end());
  const hso::ObservedFrame observed = hso::observe_frame(f, silhouette, 10000, forest::ProbeRatios{});
  HsoGoldenEnergy golden(hands.kinematics(), 100.0);
  const double e_true = golden(observed, truth);
  EXPECT_DOUBLE_EQ(e_true, 0.0);

  auto moved = [&](double dx_mm) {
    hand::HandPose p = truth;
    p.wrist_position_mm.x() += dx_mm;
    return golden(observed, p);
  };
  auto flexed = [&](double rad) {
    hand::HandPose p = truth;
    p.angles_rad[hand::articulation_dof_index("index_mcp_flex")] += rad;
    p.angles_rad[hand::articulation_dof_index("middle_pip_flex")] += rad;
    return golden(observed, p);
  };
  auto turned = [&](double rad) {
    hand::HandPose p = truth;
    const double angle = truth.rotation_axis_angle.norm();
    const Eigen::AngleAxisd r(Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(angle, angle > 0 ? Eigen::Vector3d(truth.rotation_axis_angle / angle) : Eigen::Vector3d::UnitX()));
    p.rotation_axis_angle = r.angle() * r.axis();
    return golden(observed, p);
  };
  auto scaled = [&](double s) {
    hand::HandPose p = truth;
    p.global_scale *= s;
    return golden(observed, p);
  };
  for (double e : {moved(5), moved(-5), flexed(0.3), flexed(-0.3), turned(0.1), turned(-0.1), scaled(1.08), scaled(0.92)}) EXPECT_GT(e, e_true);
  EXPECT_GT(moved(20), moved(5));
  EXPECT_GT(flexed(0.8), flexed(0.2));
  EXPECT_GT(turned(0.3), turned(0.05));
  EXPECT_EQ(golden.renders(), 15u);
}

}  // namespace
}  // namespace hf::predict
