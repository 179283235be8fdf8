#pragma once
// Stage 1a: surface normals on the organised cloud, on a grid of every `grid_step_px`-th pixel.
// "cross": n = (P(u+s,v) - P(u-s,v)) x (P(u,v+s) - P(u,v-s)), i.e. the cross product of the two
// difference vectors, each the average of the two one-sided differences over the four neighbours.
// "pcl_integral": PCL's integral-image normals (AVERAGE_3D_GRADIENT) on the organised cloud.
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/pixel_cloud.hpp"

#include <Eigen/Core>
#include <vector>

namespace hf::fingertip {

struct NormalGrid {
  int step_px = 1;
  int width = 0, height = 0;               // grid size: ceil(image / step)
  std::vector<Eigen::Vector3f> normal;     // unit, facing the camera; zero where undefined
  std::vector<std::uint8_t> defined;
  std::size_t index(int gu, int gv) const { return static_cast<std::size_t>(gv) * width + gu; }
};

NormalGrid compute_normals(const PixelCloud& cloud, const PlaneSettings& settings);
// The PCL variant (surface_normals_pcl.cpp, the only file here that includes PCL).
NormalGrid compute_normals_pcl_integral(const PixelCloud& cloud, const PlaneSettings& settings);

}  // namespace hf::fingertip
