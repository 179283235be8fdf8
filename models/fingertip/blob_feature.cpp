#include "models/fingertip/blob_feature.hpp"

#include <cmath>
#include <numbers>

namespace hf::fingertip {

int dominant_contour_point(const HandBlob& blob, const ContourPoints& contour, const PalmCircle& palm, int width_px,
                           int height_px) {
  const cv::Point2d to_arm = blob.arm_anchor_px - cv::Point2d(palm.center_px);
  int best = -1;
  float best_d = -1;
  for (int i = 0; i < contour.size(); ++i) {
    const cv::Point& p = contour.pixel(i);
    if (p.x <= 0 || p.y <= 0 || p.x >= width_px - 1 || p.y >= height_px - 1) continue;
    if (blob.base.at<std::uint8_t>(p.y, p.x)) continue;
    const cv::Point2d dir = cv::Point2d(p) - cv::Point2d(palm.center_px);
    if (dir.dot(to_arm) > 0) continue;
    const float d = (contour.xyz_mm(i) - palm.center_mm).norm();
    if (d > best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

std::vector<float> ray_distance_feature(const ContourPoints& contour, const PalmCircle& palm, int dominant_index,
                                        const ClassifierSettings& settings) {
  const int rays = settings.ray_count;
  std::vector<float> feature(rays, 0.0f);
  if (contour.size() == 0 || dominant_index < 0) return feature;
  const cv::Point2d c(palm.center_px);
  const cv::Point2d dom = cv::Point2d(contour.pixel(dominant_index)) - c;
  const double dom_angle = std::atan2(dom.y, dom.x);
  const double step = settings.ray_step_deg * std::numbers::pi / 180.0;
  std::vector<double> best_gap(rays, 1e9);
  for (int i = 0; i < contour.size(); ++i) {
    const cv::Point2d d = cv::Point2d(contour.pixel(i)) - c;
    if (d.x == 0 && d.y == 0) continue;
    double a = std::atan2(d.y, d.x) - dom_angle;
    a = std::fmod(a + 4 * std::numbers::pi, 2 * std::numbers::pi);  // [0, 2 pi)
    const int r = static_cast<int>(std::lround(a / step)) % rays;
    if (r < 0) continue;
    const double gap = std::abs(a - r * step);
    const float dist_dm = (contour.xyz_mm(i) - palm.center_mm).norm() / 100.0f;
    // Equally near (within a hundredth of a step): the farthest point, i.e. the outer silhouette.
    if (gap < best_gap[r] - 0.01 * step || (gap < best_gap[r] + 0.01 * step && dist_dm > feature[r])) {
      best_gap[r] = std::min(best_gap[r], gap);
      feature[r] = dist_dm;
    }
  }
  return feature;
}

}  // namespace hf::fingertip
