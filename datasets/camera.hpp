#pragma once
// Pinhole camera with image size, and the named presets of the benchmark cameras.
//
// uvd -> xyz (mm): x = (u - cx) d / fx, y = (v - cy) d / fy, z = d. Datasets that store y-up
// coordinates (NYU's joint_xyz) use y = (cy - v) d / fy instead; `y_up` selects that convention.
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace hf::datasets {

struct Camera {
  double fx_px = 0, fy_px = 0;  // focal lengths in pixels
  double cx_px = 0, cy_px = 0;  // principal point in pixels
  int width_px = 0, height_px = 0;
  bool y_up = false;  // xyz is y-up (NYU) rather than y-down image convention
  std::string name;

  Eigen::Vector3d uvd_to_xyz(const Eigen::Vector3d& uvd) const;
  Eigen::Vector3d xyz_to_uvd(const Eigen::Vector3d& xyz_mm) const;
  Eigen::Vector3f uvd_to_xyz(const Eigen::Vector3f& uvd) const;
  Eigen::Vector3f xyz_to_uvd(const Eigen::Vector3f& xyz_mm) const;
  // Unit-free ray direction through pixel (u, v) with z = 1 in the camera's xyz convention.
  Eigen::Vector3d ray_direction(double u_px, double v_px) const;
  bool contains(double u_px, double v_px) const {
    return u_px >= 0 && v_px >= 0 && u_px < width_px && v_px < height_px;
  }
  bool operator==(const Camera&) const = default;
};

// Named presets. Sources: ICVL (Tang et al. 2014; the focal pair used by every published error),
// NYU (Tompson et al. 2014, y-up xyz), CVAR and Dexter1 (Creative Senz3D / Interactive Gesture
// Camera ToF intrinsics as used by public trackers), Kinect v2 (libfreenect2 default depth
// intrinsics, used for MSHD-like synthetic data).
Camera icvl_camera();
Camera nyu_camera();
Camera cvar_camera();
Camera dexter1_camera();
Camera kinect2_camera();

std::vector<std::string> camera_preset_names();
// Throws hf::core::Error naming the unknown preset and listing the known ones.
Camera camera_preset(std::string_view name);

}  // namespace hf::datasets
