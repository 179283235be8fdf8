// The silver energy (Eq. 2–4) on a hand-made frame: a 40 x 30 image whose silhouette is the
// rectangle u in [10, 30), v in [10, 20) at 500 mm.
#include "models/hso/silver_energy.hpp"

#include <gtest/gtest.h>

namespace hf::hso {
namespace {

class SilverEnergy : public ::testing::Test {
 protected:
  void SetUp() override {
    datasets::Frame f;
    f.camera.fx_px = f.camera.fy_px = 100;
    f.camera.cx_px = 20, f.camera.cy_px = 15;
    f.camera.width_px = 40, f.camera.height_px = 30;
    f.depth = datasets::DepthImage(40, 30);
    std::vector<std::uint8_t> mask(40 * 30, 0);
    for (int v = 0; v < 30; ++v)
      for (int u = 0; u < 40; ++u) {
        f.depth.set(u, v, 2000);  // a far background the silhouette leaves out
        if (u >= 10 && u < 30 && v >= 10 && v < 20) f.depth.set(u, v, 500), mask[v * 40 + u] = 1;
      }
    frame_ = observe_frame(f, mask, 10000, forest::ProbeRatios{});
  }
  // The camera point projecting to pixel (u, v) at depth z.
  Eigen::Vector3d at(double u, double v, double z) const { return frame_.camera.uvd_to_xyz(Eigen::Vector3d(u, v, z)); }
  double energy(const Eigen::Vector3d& c, bool wrist = false) const {
    const std::vector<Eigen::Vector3d> children = {c};
    return silver_energy(frame_, children, wrist, s_);
  }
  ObservedFrame frame_;
  SilverSettings s_;  // τ_D 10 px, τ1 5 mm (wrist 15), τ2 250 mm, α 10 mm
};

TEST_F(SilverEnergy, ChildOnTheSurfacePaysNothing) { EXPECT_DOUBLE_EQ(energy(at(20, 15, 500)), 0.0); }

TEST_F(SilverEnergy, ChildBehindTheSurfaceWithinTau2PaysNothing) {
  EXPECT_DOUBLE_EQ(energy(at(20, 15, 500 + 100)), 0.0);
  EXPECT_DOUBLE_EQ(energy(at(20, 15, 500 + 250)), 0.0);
}

TEST_F(SilverEnergy, ChildDeeperThanTau2PaysItsExcessOverAlpha) {
  EXPECT_NEAR(energy(at(20, 15, 500 + 255)), 0.5, 1e-9);
  EXPECT_NEAR(energy(at(20, 15, 500 + 400)), 1.0, 1e-9);  // truncated at 1
}

TEST_F(SilverEnergy, ChildInFrontOfTheSurfacePaysBeyondTau1) {
  EXPECT_DOUBLE_EQ(energy(at(20, 15, 500 - 4)), 0.0);
  EXPECT_NEAR(energy(at(20, 15, 500 - 8)), 0.3, 1e-9);
  EXPECT_NEAR(energy(at(20, 15, 500 - 100)), 1.0, 1e-9);
}

TEST_F(SilverEnergy, WristHasTheWiderSafeZone) {
  EXPECT_DOUBLE_EQ(energy(at(20, 15, 500 - 10), true), 0.0);
  EXPECT_NEAR(energy(at(20, 15, 500 - 10), false), 0.5, 1e-9);
}

TEST_F(SilverEnergy, ChildOutsideTheSilhouettePaysTheTruncatedDistance) {
  EXPECT_NEAR(energy(at(34, 15, 500)), 0.5, 1e-6);  // 5 px right of the last silhouette column (29)
  EXPECT_NEAR(energy(at(20, 23, 500)), 0.4, 1e-6);  // 4 px below the last row (19)
  EXPECT_NEAR(energy(at(2, 2, 500)), 1.0, 1e-9);    // farther than τ_D: truncated
  EXPECT_NEAR(energy(at(200, 15, 500)), 1.0, 1e-9);  // off the image
}

TEST_F(SilverEnergy, SumsOverChildren) {
  const std::vector<Eigen::Vector3d> children = {at(20, 15, 500), at(34, 15, 500), at(20, 15, 500 + 255)};
  EXPECT_NEAR(silver_energy(frame_, children, false, s_), 1.0, 1e-6);
}

}  // namespace
}  // namespace hf::hso
