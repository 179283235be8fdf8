#include "models/fingertip/surface_normals.hpp"

#include <cmath>

namespace hf::fingertip {

NormalGrid compute_normals(const PixelCloud& cloud, const PlaneSettings& settings) {
  if (settings.normal_method == "pcl_integral") return compute_normals_pcl_integral(cloud, settings);
  NormalGrid g;
  g.step_px = settings.grid_step_px;
  g.width = (cloud.width_px + g.step_px - 1) / g.step_px;
  g.height = (cloud.height_px + g.step_px - 1) / g.step_px;
  g.normal.assign(static_cast<std::size_t>(g.width) * g.height, Eigen::Vector3f::Zero());
  g.defined.assign(g.normal.size(), 0);
  const int s = settings.normal_step_px;
  const float jump = static_cast<float>(settings.max_depth_jump_mm);
  for (int gv = 0; gv < g.height; ++gv)
    for (int gu = 0; gu < g.width; ++gu) {
      const int u = gu * g.step_px, v = gv * g.step_px;
      if (!cloud.ok(u, v) || !cloud.ok(u - s, v) || !cloud.ok(u + s, v) || !cloud.ok(u, v - s) || !cloud.ok(u, v + s))
        continue;
      const float d = cloud.depth_mm(u, v);
      if (std::abs(cloud.depth_mm(u - s, v) - d) > jump || std::abs(cloud.depth_mm(u + s, v) - d) > jump ||
          std::abs(cloud.depth_mm(u, v - s) - d) > jump || std::abs(cloud.depth_mm(u, v + s) - d) > jump)
        continue;
      const Eigen::Vector3f h = cloud.at(u + s, v) - cloud.at(u - s, v);
      const Eigen::Vector3f w = cloud.at(u, v + s) - cloud.at(u, v - s);
      Eigen::Vector3f n = h.cross(w);
      const float len = n.norm();
      if (len <= 0) continue;
      n /= len;
      if (n.dot(cloud.at(u, v)) > 0) n = -n;  // face the camera
      g.normal[g.index(gu, gv)] = n;
      g.defined[g.index(gu, gv)] = 1;
    }
  return g;
}

}  // namespace hf::fingertip
