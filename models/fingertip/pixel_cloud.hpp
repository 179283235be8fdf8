#pragma once
// The back-projected 3D point of every pixel of a depth image, kept in image order so that every
// stage can look up neighbours by (u, v). A lightweight twin of the PCL organised cloud (which only
// the PCL normal option builds), because the per-frame budget is 5 ms.
#include "datasets/camera.hpp"
#include "datasets/depth_image.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hf::fingertip {

struct PixelCloud {
  int width_px = 0, height_px = 0;
  std::vector<Eigen::Vector3f> xyz_mm;  // camera frame; zero where invalid
  std::vector<std::uint8_t> valid;      // 1 = a usable point

  PixelCloud() = default;
  PixelCloud(const datasets::DepthImage& depth, const datasets::Camera& camera);
  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width_px + u; }
  bool inside(int u, int v) const { return u >= 0 && v >= 0 && u < width_px && v < height_px; }
  bool ok(int u, int v) const { return inside(u, v) && valid[index(u, v)]; }
  const Eigen::Vector3f& at(int u, int v) const { return xyz_mm[index(u, v)]; }
  float depth_mm(int u, int v) const { return xyz_mm[index(u, v)].z(); }
};

}  // namespace hf::fingertip
