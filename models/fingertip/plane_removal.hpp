#pragma once
// Stage 1: planes (tables, walls) that the hand may touch. Region growing of grid pixels whose
// neighbouring normals agree (cosine similarity) on the organised cloud - not RANSAC - then an
// ordinary-least-squares fit z = a x + b y + c per region large enough to be a plane, and removal
// of the pixels near each accepted plane.
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/pixel_cloud.hpp"

#include <Eigen/Core>
#include <vector>

namespace hf::fingertip {

struct FittedPlane {
  Eigen::Vector3d coefficients;  // (a, b, c) of z = a x + b y + c, mm
  double area_m2 = 0;            // surface area of the grown region
  double rms_mm = 0;             // RMS perpendicular residual of the region's points
  std::size_t removed_pixels = 0;
  double distance_mm(const Eigen::Vector3f& p) const;
};

struct PlaneRemovalResult {
  std::vector<FittedPlane> planes;
  std::size_t regions_grown = 0;  // regions of >= 2 grid pixels, planes or not
  std::size_t removed_pixels = 0;
  // Why a frame has no plane (the error analysis): the share of grid cells with a normal, and the
  // largest grown region's area.
  double cells_with_normal_fraction = 0;
  double largest_region_m2 = 0;
};

// Marks the pixels of every accepted plane invalid in `cloud` (valid = 0).
PlaneRemovalResult remove_planes(PixelCloud& cloud, const datasets::Camera& camera, const PlaneSettings& settings);

}  // namespace hf::fingertip
