#include "models/fingertip/surface_normals.hpp"

#include <cmath>
#include <pcl/features/integral_image_normal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace hf::fingertip {

NormalGrid compute_normals_pcl_integral(const PixelCloud& cloud, const PlaneSettings& settings) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr pc(new pcl::PointCloud<pcl::PointXYZ>(cloud.width_px, cloud.height_px));
  const float nan = std::nanf("");
  for (int v = 0; v < cloud.height_px; ++v)
    for (int u = 0; u < cloud.width_px; ++u) {
      const auto& p = cloud.at(u, v);
      (*pc)(u, v) = cloud.ok(u, v) ? pcl::PointXYZ(p.x(), p.y(), p.z()) : pcl::PointXYZ(nan, nan, nan);
    }
  pc->is_dense = false;
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setNormalEstimationMethod(ne.AVERAGE_3D_GRADIENT);
  // PCL compares neighbouring depths in the cloud's units (mm here) when it decides where a surface ends.
  ne.setMaxDepthChangeFactor(static_cast<float>(settings.region_max_offset_mm));
  ne.setNormalSmoothingSize(static_cast<float>(2 * settings.normal_step_px));
  ne.setInputCloud(pc);
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);

  NormalGrid g;
  g.step_px = settings.grid_step_px;
  g.width = (cloud.width_px + g.step_px - 1) / g.step_px;
  g.height = (cloud.height_px + g.step_px - 1) / g.step_px;
  g.normal.assign(static_cast<std::size_t>(g.width) * g.height, Eigen::Vector3f::Zero());
  g.defined.assign(g.normal.size(), 0);
  for (int gv = 0; gv < g.height; ++gv)
    for (int gu = 0; gu < g.width; ++gu) {
      const pcl::Normal& n = normals(gu * g.step_px, gv * g.step_px);
      if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z)) continue;
      Eigen::Vector3f e(n.normal_x, n.normal_y, n.normal_z);
      if (e.norm() <= 0) continue;
      e.normalize();
      if (e.dot(cloud.at(gu * g.step_px, gv * g.step_px)) > 0) e = -e;
      g.normal[g.index(gu, gv)] = e;
      g.defined[g.index(gu, gv)] = 1;
    }
  return g;
}

}  // namespace hf::fingertip
