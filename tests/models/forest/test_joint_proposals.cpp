#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/random_stream.hpp"
#include "models/forest/hand_parts/part_joint_regressor.hpp"
#include "models/forest/hand_parts/part_mean_shift.hpp"

#include <gtest/gtest.h>

namespace hf::forest {

TEST(PartMeanShift, FindsTheDensestClusterOfEachPart) {
  // Part 0: a dense cluster at (10, 0, 400) and a sparse one at (80, 0, 400); part 2 absent.
  datasets::Frame f;
  f.camera = datasets::icvl_camera();
  f.depth = datasets::DepthImage(320, 240);
  FrameLabelling l;
  l.width_px = 320, l.class_count = 17;
  core::RandomStream rng(1);
  auto add = [&](double x_mm, double y_mm, double z_mm, int part, double p) {
    const Eigen::Vector3d uvd = f.camera.xyz_to_uvd(Eigen::Vector3d(x_mm, y_mm, z_mm));
    const int u = static_cast<int>(std::lround(uvd.x())), v = static_cast<int>(std::lround(uvd.y()));
    if (f.depth.valid(u, v)) return;
    f.depth.set(u, v, static_cast<float>(z_mm));
    l.pixel.push_back(static_cast<std::uint32_t>(v * 320 + u));
    for (int c = 0; c < 17; ++c) l.posterior.push_back(c == part ? static_cast<float>(p) : static_cast<float>((1 - p) / 16));
  };
  for (int i = 0; i < 200; ++i) add(10 + rng.uniform(-6, 6), rng.uniform(-6, 6), 400, 0, 0.9);
  for (int i = 0; i < 60; ++i) add(80 + rng.uniform(-6, 6), rng.uniform(-6, 6), 400, 0, 0.9);
  for (int i = 0; i < 50; ++i) add(-40 + rng.uniform(-5, 5), 30 + rng.uniform(-5, 5), 420, 1, 0.8);
  const PartCentres c = part_modes(l, f, MeanShiftSettings{});
  ASSERT_TRUE(c.valid[0]);
  ASSERT_TRUE(c.valid[1]);
  EXPECT_FALSE(c.valid[2]);
  EXPECT_LT((c.xyz_mm.col(0) - Eigen::Vector3d(10, 0, 400)).norm(), 4.0);
  EXPECT_LT((c.xyz_mm.col(1) - Eigen::Vector3d(-40, 30, 420)).norm(), 4.0);
}

TEST(PartJointRegressor, FitRecoversLineParametersAndDepthPushBack) {
  // Joints generated exactly as m_a + t (m_b - m_a) + zeta e_z with t = 0.3, zeta = 8 mm.
  const PartJointRegressor prior = PartJointRegressor::skeleton_prior();
  std::vector<PartCentres> centres;
  std::vector<datasets::JointPositions> joints;
  core::RandomStream rng(3);
  for (int f = 0; f < 20; ++f) {
    PartCentres c;
    for (int p = 0; p < 17; ++p) {
      c.xyz_mm.col(p) = Eigen::Vector3d(rng.uniform(-80, 80), rng.uniform(-80, 80), rng.uniform(350, 450));
      c.valid[p] = 1;
    }
    datasets::JointPositions j(21);
    for (int k = 0; k < 21; ++k)
      j.set(k, c.xyz_mm.col(prior.part_a[k]) + 0.3 * (c.xyz_mm.col(prior.part_b[k]) - c.xyz_mm.col(prior.part_a[k])) +
                   Eigen::Vector3d(0, 0, 8));
    centres.push_back(c);
    joints.push_back(j);
  }
  PartJointRegressor r = prior;
  r.fit(centres, joints);
  EXPECT_EQ(r.fitted_frames, 20u);
  for (int k = 0; k < 21; ++k) {
    EXPECT_NEAR(r.t[k], 0.3, 1e-9);
    EXPECT_NEAR(r.zeta_mm[k], 8.0, 1e-7);
  }
  const datasets::JointPositions out = r.apply(centres[4]);
  EXPECT_EQ(out.valid_count(), 21);
  EXPECT_LT((out.xyz_mm - joints[4].xyz_mm).norm(), 1e-6);
  // Missing parts fall back; no parts at all give no joints.
  EXPECT_EQ(r.apply(PartCentres{}).valid_count(), 0);
}

}  // namespace hf::forest
