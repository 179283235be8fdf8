#pragma once
// NYU hand pose labels (Tompson et al., TOG 2014): joint_data.mat holds
//   joint_names  1x36 cell of char
//   joint_uvd    [K, N, 36, 3] double: u px, v px, d mm, per kinect K and frame N
//   joint_xyz    [K, N, 36, 3] double: x, y (up), z mm
// stored column-major (element (k, i, j, c) at k + K (i + N (j + 36 c))). Both arrays are read and
// cross-checked: xyz from uvd through the y-up NYU camera must agree with joint_xyz.
#include "datasets/camera.hpp"
#include "datasets/mat_file.hpp"

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace hf::datasets {

inline constexpr int kNyuJointCount = 36;

class NyuLabels {
 public:
  // Throws hf::core::Error naming the file and variable when one is missing or has the wrong shape.
  explicit NyuLabels(const std::filesystem::path& joint_data_mat);

  int kinect_count() const { return kinects_; }
  std::size_t frame_count() const { return frames_; }
  const std::vector<std::string>& joint_names() const { return names_; }
  // kinect is 1-based (the K of depth_K_NNNNNNN.png), frame and joint 0-based.
  Eigen::Vector3d uvd(int kinect, std::size_t frame, int joint) const;
  Eigen::Vector3d xyz_mm(int kinect, std::size_t frame, int joint) const;
  // Largest distance (mm) over all frames and joints of `kinect` between joint_xyz and joint_uvd
  // lifted through `camera`; `worst_frame` receives the 0-based frame where it occurs.
  double max_uvd_xyz_disagreement_mm(int kinect, const Camera& camera, std::size_t* worst_frame = nullptr) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  double at(const std::vector<double>& a, int k, std::size_t i, int j, int c) const {
    return a[static_cast<std::size_t>(k) + kinects_ * (i + frames_ * (static_cast<std::size_t>(j) + kNyuJointCount * c))];
  }
  std::filesystem::path path_;
  int kinects_ = 0;
  std::size_t frames_ = 0;
  std::vector<std::string> names_;
  std::vector<double> uvd_, xyz_;
};

}  // namespace hf::datasets
