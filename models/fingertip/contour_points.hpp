#pragma once
// A blob contour lifted to 3D: each contour pixel's depth is the median over a window of
// neighbouring contour pixels (the paper's 5-pixel median, which suppresses the mixed depths of
// silhouette pixels), then back-projected. Arc length is accumulated in 3D so that the later stages
// can walk "a set distance along the contour" in millimetres.
#include "models/fingertip/pixel_cloud.hpp"

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace hf::fingertip {

class ContourPoints {
 public:
  ContourPoints() = default;
  ContourPoints(const std::vector<cv::Point>& contour, const PixelCloud& cloud, const cv::Mat& mask,
                const datasets::Camera& camera, int median_window_px);

  int size() const { return static_cast<int>(pixels_.size()); }
  const cv::Point& pixel(int i) const { return pixels_[wrap(i)]; }
  const Eigen::Vector3f& xyz_mm(int i) const { return xyz_[wrap(i)]; }
  float depth_mm(int i) const { return xyz_[wrap(i)].z(); }
  int wrap(int i) const {
    const int n = size();
    return ((i % n) + n) % n;
  }
  // Index reached by walking from `i` in direction `step` (+1/-1) until `arc_mm` of contour
  // length is covered (at most once round the contour).
  int walk(int i, int step, double arc_mm) const;
  // Angle in degrees at point i between the contour points `arc_mm` before and after it: small at a
  // sharp tip, 180 on a straight edge.
  double angle_deg(int i, double arc_mm) const;

 private:
  std::vector<cv::Point> pixels_;
  std::vector<Eigen::Vector3f> xyz_;
  std::vector<float> segment_mm_;  // length from point i to point i+1
};

}  // namespace hf::fingertip
