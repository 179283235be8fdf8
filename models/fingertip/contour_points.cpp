#include "models/fingertip/contour_points.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hf::fingertip {

ContourPoints::ContourPoints(const std::vector<cv::Point>& contour, const PixelCloud& cloud, const cv::Mat& mask,
                             const datasets::Camera& camera, int median_window_px)
    : pixels_(contour) {
  const int n = static_cast<int>(contour.size());
  std::vector<float> raw(n, 0.0f);
  for (int i = 0; i < n; ++i) {
    const cv::Point& p = contour[i];
    // A contour pixel is inside the mask by construction; fall back to the nearest masked
    // neighbour if the point itself carries no reading.
    float d = cloud.ok(p.x, p.y) && mask.at<std::uint8_t>(p.y, p.x) ? cloud.depth_mm(p.x, p.y) : 0.0f;
    for (int r = 1; d <= 0 && r <= 2; ++r)
      for (int dv = -r; dv <= r && d <= 0; ++dv)
        for (int du = -r; du <= r && d <= 0; ++du) {
          const int u = p.x + du, v = p.y + dv;
          if (cloud.ok(u, v) && mask.at<std::uint8_t>(v, u)) d = cloud.depth_mm(u, v);
        }
    raw[i] = d;
  }
  xyz_.resize(n);
  const int half = median_window_px / 2;
  std::vector<float> window;
  const float inv_fx = static_cast<float>(1.0 / camera.fx_px), inv_fy = static_cast<float>(1.0 / camera.fy_px);
  const float y_sign = camera.y_up ? -1.0f : 1.0f;
  for (int i = 0; i < n; ++i) {
    window.clear();
    for (int k = -half; k <= half; ++k) {
      const float d = raw[((i + k) % n + n) % n];
      if (d > 0) window.push_back(d);
    }
    float d = 0;
    if (!window.empty()) {
      std::nth_element(window.begin(), window.begin() + window.size() / 2, window.end());
      d = window[window.size() / 2];
    }
    const cv::Point& p = contour[i];
    xyz_[i] = {static_cast<float>(p.x - camera.cx_px) * d * inv_fx, y_sign * static_cast<float>(p.y - camera.cy_px) * d * inv_fy, d};
  }
  segment_mm_.resize(n);
  for (int i = 0; i < n; ++i) segment_mm_[i] = (xyz_[(i + 1) % n] - xyz_[i]).norm();
}

int ContourPoints::walk(int i, int step, double arc_mm) const {
  const int n = size();
  double covered = 0;
  int j = wrap(i);
  for (int k = 0; k < n && covered < arc_mm; ++k) {
    covered += step > 0 ? segment_mm_[j] : segment_mm_[wrap(j - 1)];
    j = wrap(j + step);
  }
  return j;
}

double ContourPoints::angle_deg(int i, double arc_mm) const {
  const Eigen::Vector3f a = xyz_mm(walk(i, -1, arc_mm)) - xyz_mm(i);
  const Eigen::Vector3f b = xyz_mm(walk(i, +1, arc_mm)) - xyz_mm(i);
  const float la = a.norm(), lb = b.norm();
  if (la <= 0 || lb <= 0) return 180.0;
  return std::acos(std::clamp(a.dot(b) / (la * lb), -1.0f, 1.0f)) * 180.0 / std::numbers::pi;
}

}  // namespace hf::fingertip
