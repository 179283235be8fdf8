#include "datasets/camera.hpp"

#include "datasets/core/error.hpp"

#include <gtest/gtest.h>

namespace hf::datasets {

TEST(Camera, UvdXyzRoundTripForEveryPreset) {
  for (const std::string& name : camera_preset_names()) {
    const Camera cam = camera_preset(name);
    for (double u : {0.0, 17.5, cam.cx_px, cam.width_px - 1.0})
      for (double v : {0.0, 33.25, cam.cy_px, cam.height_px - 1.0})
        for (double d : {250.0, 731.0, 1800.0}) {
          const Eigen::Vector3d uvd(u, v, d);
          const Eigen::Vector3d back = cam.xyz_to_uvd(cam.uvd_to_xyz(uvd));
          EXPECT_NEAR((back - uvd).norm(), 0.0, 1e-9) << name;
        }
  }
}

TEST(Camera, IcvlKnownValue) {
  // x = (u - cx) d / fx with the published ICVL focal pair.
  const Eigen::Vector3d p = icvl_camera().uvd_to_xyz(Eigen::Vector3d(200, 100, 400));
  EXPECT_NEAR(p.x(), (200 - 160) * 400 / 240.99, 1e-12);
  EXPECT_NEAR(p.y(), (100 - 120) * 400 / 240.96, 1e-12);
  EXPECT_DOUBLE_EQ(p.z(), 400);
}

TEST(Camera, NyuIsYUp) {
  const Camera nyu = nyu_camera();
  EXPECT_TRUE(nyu.y_up);
  // y = (240 - v) z / fy: a point above the principal point has positive y.
  const Eigen::Vector3d p = nyu.uvd_to_xyz(Eigen::Vector3d(320, 140, 800));
  EXPECT_NEAR(p.y(), 100 * 800 / 587.075073, 1e-9);
  EXPECT_GT(p.y(), 0);
  const Eigen::Vector3d ray = nyu.ray_direction(320, 140);
  EXPECT_NEAR(ray.y() * 800, p.y(), 1e-9);
}

TEST(Camera, PresetsHaveTheBenchmarkIntrinsics) {
  EXPECT_EQ(nyu_camera().width_px, 640);
  EXPECT_DOUBLE_EQ(nyu_camera().fx_px, 588.036865);
  EXPECT_DOUBLE_EQ(cvar_camera().fy_px, 230.494);
  EXPECT_EQ(dexter1_camera().height_px, 240);
  EXPECT_DOUBLE_EQ(icvl_camera().fy_px, 240.96);
}

TEST(Camera, UnknownPresetNamesTheKnownOnes) {
  try {
    camera_preset("kinect9");
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("kinect9"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("icvl"), std::string::npos);
  }
}

}  // namespace hf::datasets
