#pragma once
// Depth image -> PCL point cloud. PCL's headers are heavy: this header only forward-declares the
// cloud type, and only depth_cloud.cpp includes PCL.
#include "datasets/camera.hpp"
#include "datasets/depth_image.hpp"

#include <memory>

namespace pcl {
struct PointXYZ;
template <typename PointT> class PointCloud;
}  // namespace pcl

namespace hf::datasets {

using PointCloudXYZ = pcl::PointCloud<pcl::PointXYZ>;

// Organised cloud (width x height of the image): invalid pixels are NaN points, is_dense false.
std::shared_ptr<PointCloudXYZ> to_organized_cloud(const DepthImage& depth, const Camera& camera);
// Unorganised cloud of the valid pixels only.
std::shared_ptr<PointCloudXYZ> to_point_cloud(const DepthImage& depth, const Camera& camera);

}  // namespace hf::datasets
