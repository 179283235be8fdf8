#include "datasets/physical_limits.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::datasets {

namespace {
void need(bool ok, std::string_view where, std::string_view field, double value, std::string_view range) {
  if (!ok) throw core::Error(fmt::format("{}: {} is {}, outside {}", where, field, value, range));
}
}  // namespace

void check_camera(const Camera& c, std::string_view where) {
  const std::string focal = fmt::format("(0, {}] px", kMaxFocalPx), side = fmt::format("[1, {}] px", kMaxImageSidePx);
  need(std::isfinite(c.fx_px) && c.fx_px > 0 && c.fx_px <= kMaxFocalPx, where, "camera_fx_px", c.fx_px, focal);
  need(std::isfinite(c.fy_px) && c.fy_px > 0 && c.fy_px <= kMaxFocalPx, where, "camera_fy_px", c.fy_px, focal);
  need(c.width_px >= 1 && c.width_px <= kMaxImageSidePx, where, "camera_width_px", c.width_px, side);
  need(c.height_px >= 1 && c.height_px <= kMaxImageSidePx, where, "camera_height_px", c.height_px, side);
  need(std::isfinite(c.cx_px) && c.cx_px >= 0 && c.cx_px <= c.width_px, where, "camera_cx_px", c.cx_px,
       fmt::format("the image [0, {}] px", c.width_px));
  need(std::isfinite(c.cy_px) && c.cy_px >= 0 && c.cy_px <= c.height_px, where, "camera_cy_px", c.cy_px,
       fmt::format("the image [0, {}] px", c.height_px));
}

void check_joint_xyz(const Eigen::Vector3d& p, std::string_view where, std::string_view field) {
  const std::string lateral = fmt::format("[-{0}, {0}] mm", kMaxLateralMm);
  need(std::isfinite(p.x()) && std::abs(p.x()) <= kMaxLateralMm, where, fmt::format("{} x", field), p.x(), lateral);
  need(std::isfinite(p.y()) && std::abs(p.y()) <= kMaxLateralMm, where, fmt::format("{} y", field), p.y(), lateral);
  need(std::isfinite(p.z()) && p.z() > 0 && p.z() <= kMaxDepthMm, where, fmt::format("{} z", field), p.z(),
       fmt::format("(0, {}] mm", kMaxDepthMm));
}

void check_joint_uvd(const Eigen::Vector3d& p, std::string_view where, std::string_view field) {
  const std::string pixel = fmt::format("[-{0}, {0}] px", kMaxPixelCoordinatePx);
  need(std::isfinite(p.x()) && std::abs(p.x()) <= kMaxPixelCoordinatePx, where, fmt::format("{} u", field), p.x(), pixel);
  need(std::isfinite(p.y()) && std::abs(p.y()) <= kMaxPixelCoordinatePx, where, fmt::format("{} v", field), p.y(), pixel);
  need(std::isfinite(p.z()) && p.z() <= kMaxDepthMm, where, fmt::format("{} d", field), p.z(), fmt::format("at most {} mm", kMaxDepthMm));
}

}  // namespace hf::datasets
