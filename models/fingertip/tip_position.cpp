#include "models/fingertip/tip_position.hpp"

#include "models/fingertip/tip_surface_depth.hpp"

#include <algorithm>
#include <cmath>

namespace hf::fingertip {

namespace {

Keypoint at_contour(const ContourPoints& contour, int index) {
  Keypoint k;
  k.xyz_mm = contour.xyz_mm(index).cast<double>();
  k.uv_px = {static_cast<double>(contour.pixel(index).x), static_cast<double>(contour.pixel(index).y)};
  k.valid = contour.depth_mm(index) > 0;
  return k;
}

}  // namespace

Keypoint locate_fingertip(int index, const ContourPoints& contour, const HandBlob& blob, const PixelCloud& cloud,
                          const datasets::Camera& camera, const FingertipSettings& s) {
  Keypoint k = at_contour(contour, index);
  const double rim_depth_mm = contour.depth_mm(index);
  if (rim_depth_mm <= 0) return k;
  const cv::Point tip = contour.pixel(index);
  // Finger axis: from the tip towards the midpoint of the two contour points either side.
  const cv::Point2d mid = 0.5 * (cv::Point2d(contour.pixel(contour.walk(index, -1, s.local_curvature_mm))) +
                                 cv::Point2d(contour.pixel(contour.walk(index, +1, s.local_curvature_mm))));
  cv::Point2d dir = mid - cv::Point2d(tip);
  const double len = std::hypot(dir.x, dir.y);
  double u = tip.x, v = tip.y;
  if (len > 0 && s.tip_inset_mm > 0) {
    const double inset_px = s.tip_inset_mm * camera.fx_px / rim_depth_mm;
    dir /= len;
    u += dir.x * inset_px;
    v += dir.y * inset_px;
  }
  const int cu = static_cast<int>(std::lround(u)), cv_ = static_cast<int>(std::lround(v));
  if (!cloud.inside(cu, cv_) || !blob.mask.at<std::uint8_t>(cv_, cu)) return k;
  const double depth_mm = median_surface_depth_mm(cu, cv_, s.tip_depth_disc_px, [&](int a, int b) {
    return cloud.ok(a, b) && blob.mask.at<std::uint8_t>(b, a) ? cloud.depth_mm(a, b) : 0.0f;
  });
  if (depth_mm <= 0) return k;
  Keypoint out;
  out.uv_px = {u, v};
  out.xyz_mm = camera.uvd_to_xyz(Eigen::Vector3d(u, v, depth_mm));
  out.xyz_mm += out.xyz_mm.normalized() * s.finger_radius_mm;
  out.valid = true;
  return out;
}

}  // namespace hf::fingertip
