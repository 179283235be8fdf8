#include "models/fingertip/pixel_cloud.hpp"

namespace hf::fingertip {

PixelCloud::PixelCloud(const datasets::DepthImage& depth, const datasets::Camera& camera)
    : width_px(depth.width()), height_px(depth.height()),
      xyz_mm(depth.size(), Eigen::Vector3f::Zero()), valid(depth.valid_mask().begin(), depth.valid_mask().end()) {
  const float inv_fx = static_cast<float>(1.0 / camera.fx_px), inv_fy = static_cast<float>(1.0 / camera.fy_px);
  const float cx = static_cast<float>(camera.cx_px), cy = static_cast<float>(camera.cy_px);
  const float y_sign = camera.y_up ? -1.0f : 1.0f;
  for (int v = 0; v < height_px; ++v)
    for (int u = 0; u < width_px; ++u) {
      const std::size_t i = index(u, v);
      if (!valid[i]) continue;
      const float d = depth.depth_mm(u, v);
      xyz_mm[i] = {(u - cx) * d * inv_fx, y_sign * (v - cy) * d * inv_fy, d};
    }
}

}  // namespace hf::fingertip
