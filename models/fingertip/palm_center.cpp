#include "models/fingertip/palm_center.hpp"

#include <opencv2/imgproc.hpp>

namespace hf::fingertip {

PalmCircle find_palm_center(const HandBlob& blob, const PixelCloud& cloud, const datasets::Camera& camera) {
  cv::Mat dist;
  cv::distanceTransform(blob.mask, dist, cv::DIST_L2, cv::DIST_MASK_5);
  PalmCircle palm;
  double best = -1;
  for (int v = 0; v < dist.rows; ++v) {
    const float* row = dist.ptr<float>(v);
    const std::uint8_t* m = blob.mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < dist.cols; ++u) {
      if (!m[u] || !cloud.ok(u, v)) continue;
      const double r_mm = row[u] * cloud.depth_mm(u, v) / camera.fx_px;
      if (r_mm > best) {
        best = r_mm;
        palm.center_px = {u, v};
        palm.radius_px = row[u];
      }
    }
  }
  if (best < 0) return palm;
  palm.radius_mm = best;
  palm.center_mm = cloud.at(palm.center_px.x, palm.center_px.y);
  return palm;
}

}  // namespace hf::fingertip
