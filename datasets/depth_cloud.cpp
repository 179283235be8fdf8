#include "datasets/depth_cloud.hpp"

#include <limits>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace hf::datasets {

namespace {
pcl::PointXYZ back_project(const Camera& camera, int u, int v, float d) {
  const Eigen::Vector3d p = camera.uvd_to_xyz(Eigen::Vector3d(u, v, d));
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}
}  // namespace

std::shared_ptr<PointCloudXYZ> to_organized_cloud(const DepthImage& depth, const Camera& camera) {
  auto cloud = std::make_shared<PointCloudXYZ>(depth.width(), depth.height());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < depth.height(); ++v)
    for (int u = 0; u < depth.width(); ++u)
      (*cloud)(u, v) = depth.valid(u, v) ? back_project(camera, u, v, depth.depth_mm(u, v)) : pcl::PointXYZ(nan, nan, nan);
  cloud->is_dense = depth.valid_count() == depth.size();
  return cloud;
}

std::shared_ptr<PointCloudXYZ> to_point_cloud(const DepthImage& depth, const Camera& camera) {
  auto cloud = std::make_shared<PointCloudXYZ>();
  cloud->reserve(depth.valid_count());
  for (int v = 0; v < depth.height(); ++v)
    for (int u = 0; u < depth.width(); ++u)
      if (depth.valid(u, v)) cloud->push_back(back_project(camera, u, v, depth.depth_mm(u, v)));
  return cloud;
}

}  // namespace hf::datasets
