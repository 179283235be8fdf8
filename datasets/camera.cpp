#include "datasets/camera.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>

namespace hf::datasets {

Eigen::Vector3d Camera::uvd_to_xyz(const Eigen::Vector3d& uvd) const {
  const double d = uvd.z();
  const double y = y_up ? (cy_px - uvd.y()) * d / fy_px : (uvd.y() - cy_px) * d / fy_px;
  return {(uvd.x() - cx_px) * d / fx_px, y, d};
}

Eigen::Vector3d Camera::xyz_to_uvd(const Eigen::Vector3d& p) const {
  const double z = p.z();
  const double v = y_up ? cy_px - p.y() * fy_px / z : cy_px + p.y() * fy_px / z;
  return {cx_px + p.x() * fx_px / z, v, z};
}

Eigen::Vector3f Camera::uvd_to_xyz(const Eigen::Vector3f& uvd) const {
  return uvd_to_xyz(Eigen::Vector3d(uvd.cast<double>())).cast<float>();
}

Eigen::Vector3f Camera::xyz_to_uvd(const Eigen::Vector3f& p) const {
  return xyz_to_uvd(Eigen::Vector3d(p.cast<double>())).cast<float>();
}

Eigen::Vector3d Camera::ray_direction(double u_px, double v_px) const {
  const double y = (v_px - cy_px) / fy_px;
  return {(u_px - cx_px) / fx_px, y_up ? -y : y, 1.0};
}

Camera icvl_camera() { return {240.99, 240.96, 160, 120, 320, 240, false, "icvl"}; }
Camera nyu_camera() { return {588.036865, 587.075073, 320, 240, 640, 480, true, "nyu"}; }
Camera cvar_camera() { return {224.502, 230.494, 160, 120, 320, 240, false, "cvar"}; }
Camera dexter1_camera() { return {224.502, 230.494, 160, 120, 320, 240, false, "dexter1"}; }
Camera kinect2_camera() { return {365.456, 365.456, 254.878, 205.395, 512, 424, false, "kinect2"}; }

std::vector<std::string> camera_preset_names() { return {"icvl", "nyu", "cvar", "dexter1", "kinect2"}; }

Camera camera_preset(std::string_view name) {
  if (name == "icvl") return icvl_camera();
  if (name == "nyu") return nyu_camera();
  if (name == "cvar") return cvar_camera();
  if (name == "dexter1") return dexter1_camera();
  if (name == "kinect2" || name == "mshd") return kinect2_camera();
  throw core::Error(fmt::format("unknown camera preset '{}' (known: icvl, nyu, cvar, dexter1, kinect2)", name));
}

}  // namespace hf::datasets
