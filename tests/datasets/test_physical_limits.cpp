// The physical limits every reader checks (datasets/physical_limits.hpp), the camera as read from
// HDF5, and the TOML walker's ranged setters: each bad value is an error naming where and what.
#include "datasets/physical_limits.hpp"

#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/toml_settings.hpp"
#include "tests/datasets/error_of.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <limits>

namespace hf::datasets {

namespace {
using test::error_of;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST(PhysicalLimits, EveryPresetCameraPasses) {
  for (const std::string& name : camera_preset_names()) EXPECT_EQ(error_of([&] { check_camera(camera_preset(name), name); }), "") << name;
}

TEST(PhysicalLimits, ImpossibleCamerasNameTheAttribute) {
  Camera c = icvl_camera();
  c.fx_px = 0;
  EXPECT_EQ(error_of([&] { check_camera(c, "p.h5"); }), "p.h5: camera_fx_px is 0, outside (0, 100000] px");
  c = icvl_camera();
  c.fy_px = kNan;
  EXPECT_EQ(error_of([&] { check_camera(c, "p.h5"); }), "p.h5: camera_fy_px is nan, outside (0, 100000] px");
  c = icvl_camera();
  c.cx_px = 321;
  EXPECT_EQ(error_of([&] { check_camera(c, "p.h5"); }), "p.h5: camera_cx_px is 321, outside the image [0, 320] px");
  c = icvl_camera();
  c.height_px = 0;
  EXPECT_EQ(error_of([&] { check_camera(c, "p.h5"); }), "p.h5: camera_height_px is 0, outside [1, 32768] px");
}

TEST(PhysicalLimits, JointsOutsideTheSensorsReachAreErrors) {
  EXPECT_EQ(error_of([] { check_joint_xyz({10, -20, 400}, "f", "joint 3"); }), "");
  EXPECT_EQ(error_of([] { check_joint_xyz({10, -20, 0}, "f", "joint 3"); }), "f: joint 3 z is 0, outside (0, 10000] mm");
  EXPECT_EQ(error_of([] { check_joint_xyz({kNan, 0, 400}, "f", "joint 3"); }), "f: joint 3 x is nan, outside [-10000, 10000] mm");
  EXPECT_EQ(error_of([] { check_joint_xyz({0, 1e30, 400}, "f", "joint 3"); }), "f: joint 3 y is 1e+30, outside [-10000, 10000] mm");
  // Ground truth marks missing joints with d <= 0: the sign of d is the caller's rule.
  EXPECT_EQ(error_of([] { check_joint_uvd({0, 0, 0}, "f", "joint 0"); }), "");
  EXPECT_EQ(error_of([] { check_joint_uvd({-40, 250, 300}, "f", "joint 0"); }), "");
  EXPECT_EQ(error_of([] { check_joint_uvd({160, 120, 1e300}, "f", "joint 0"); }), "f: joint 0 d is 1e+300, outside at most 10000 mm");
  EXPECT_EQ(error_of([] { check_joint_uvd({1e30, 120, 300}, "f", "joint 0"); }), "f: joint 0 u is 1e+30, outside [-32768, 32768] px");
}

TEST(PhysicalLimits, ReadCameraRefusesWhatCannotBe) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "hf_camera_limits.h5";
  {
    H5::H5File f(p.string(), H5F_ACC_TRUNC);
    H5::Group root = f.openGroup("/");
    Camera c = icvl_camera();
    c.fx_px = kNan;
    h5::write_camera(root, c);
  }
  const H5::H5File f(p.string(), H5F_ACC_RDONLY);
  EXPECT_EQ(error_of([&] { h5::read_camera(f.openGroup("/"), "cam.h5"); }), "cam.h5: camera_fx_px is nan, outside (0, 100000] px");
}

TEST(TomlSettings, RealsAreFiniteAndInTheirRange) {
  double radius = 1, any = 1;
  const std::map<std::string, core::TomlSetter> setters = {{"radius_mm", core::toml_into::real(radius, 0, 100, true)},
                                                           {"any", core::toml_into::real(any)}};
  const auto apply = [&](const char* text) { core::apply_toml_settings(toml::parse(text), "s.toml", setters); };
  EXPECT_EQ(error_of([&] { apply("radius_mm = 5.5"); }), "");
  EXPECT_EQ(radius, 5.5);
  EXPECT_EQ(error_of([&] { apply("radius_mm = 0.0"); }), "s.toml:1: setting 'radius_mm' must be in (0, 100], not 0");
  EXPECT_EQ(error_of([&] { apply("radius_mm = -3"); }), "s.toml:1: setting 'radius_mm' must be in (0, 100], not -3");
  EXPECT_EQ(error_of([&] { apply("radius_mm = nan"); }), "s.toml:1: setting 'radius_mm' must be in (0, 100], not nan");
  EXPECT_NE(error_of([&] { apply("any = inf"); }).find("setting 'any' must be in"), std::string::npos);
  EXPECT_NE(error_of([&] { apply("any = nan"); }).find("setting 'any' must be in"), std::string::npos);
  EXPECT_EQ(radius, 5.5);  // a refused value leaves the setting as it was
}

TEST(TomlSettings, WholeNumbersOutsideTheirRangeNameTheRange) {
  std::size_t frames = 1;
  const std::map<std::string, core::TomlSetter> setters = {{"frames", core::toml_into::integer(frames, 1, 10'000'000)}};
  EXPECT_EQ(error_of([&] { core::apply_toml_settings(toml::parse("frames = 1000000000000"), "s.toml", setters); }),
            "s.toml:1: setting 'frames' must be in [1, 10000000], not 1000000000000");
  EXPECT_EQ(error_of([&] { core::apply_toml_settings(toml::parse("frames = -1"), "s.toml", setters); }),
            "s.toml:1: setting 'frames' must be in [1, 10000000], not -1");
}

}  // namespace hf::datasets
