#include "datasets/nyu_labels.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>

namespace hf::datasets {

namespace {
std::string shape_string(const std::vector<std::size_t>& dims) {
  std::string s;
  for (std::size_t i = 0; i < dims.size(); ++i) s += fmt::format("{}{}", i ? "x" : "", dims[i]);
  return s;
}

void check_shape(const std::string& name, const std::vector<std::size_t>& dims, const std::filesystem::path& path) {
  const bool ok = dims.size() == 4 && dims[0] >= 1 && dims[2] == kNyuJointCount && dims[3] == 3;
  if (!ok)
    throw core::Error(fmt::format("{}: variable '{}' has shape {}, expected [kinects, frames, {}, 3]", path.string(), name,
                            shape_string(dims), kNyuJointCount));
}
}  // namespace

NyuLabels::NyuLabels(const std::filesystem::path& path) : path_(path) {
  const MatFile mat(path);
  // Both shapes from the headers first: a file of the wrong layout is refused before any data is read.
  const std::vector<std::size_t> uvd_dims = mat.dims("joint_uvd");
  check_shape("joint_uvd", uvd_dims, path);
  const std::vector<std::size_t> xyz_dims = mat.dims("joint_xyz");
  check_shape("joint_xyz", xyz_dims, path);
  if (uvd_dims != xyz_dims)
    throw core::Error(fmt::format("{}: variable 'joint_xyz' has shape {} but 'joint_uvd' has {}", path.string(),
                            shape_string(xyz_dims), shape_string(uvd_dims)));
  MatArray uvd = mat.read_array("joint_uvd");
  MatArray xyz = mat.read_array("joint_xyz");
  if (uvd.dims != uvd_dims || xyz.dims != xyz_dims)  // the header read and the full read must agree
    throw core::Error(fmt::format("{}: variable 'joint_uvd' or 'joint_xyz' changed shape between its header and its data",
                            path.string()));
  kinects_ = static_cast<int>(uvd.dims[0]);
  frames_ = uvd.dims[1];
  uvd_ = std::move(uvd.data);
  xyz_ = std::move(xyz.data);
  if (mat.has("joint_names")) {
    names_ = mat.read_strings("joint_names");
    if (names_.size() != kNyuJointCount)
      throw core::Error(fmt::format("{}: variable 'joint_names' holds {} names, expected {}", path.string(), names_.size(),
                              kNyuJointCount));
  }
}

Eigen::Vector3d NyuLabels::uvd(int kinect, std::size_t frame, int joint) const {
  if (kinect < 1 || kinect > kinects_ || frame >= frames_ || joint < 0 || joint >= kNyuJointCount)
    throw core::Error(fmt::format("{}: no label for kinect {} frame {} joint {} ({} kinects, {} frames)", path_.string(), kinect,
                            frame + 1, joint, kinects_, frames_));
  return {at(uvd_, kinect - 1, frame, joint, 0), at(uvd_, kinect - 1, frame, joint, 1), at(uvd_, kinect - 1, frame, joint, 2)};
}

Eigen::Vector3d NyuLabels::xyz_mm(int kinect, std::size_t frame, int joint) const {
  if (kinect < 1 || kinect > kinects_ || frame >= frames_ || joint < 0 || joint >= kNyuJointCount)
    throw core::Error(fmt::format("{}: no label for kinect {} frame {} joint {} ({} kinects, {} frames)", path_.string(), kinect,
                            frame + 1, joint, kinects_, frames_));
  return {at(xyz_, kinect - 1, frame, joint, 0), at(xyz_, kinect - 1, frame, joint, 1), at(xyz_, kinect - 1, frame, joint, 2)};
}

double NyuLabels::max_uvd_xyz_disagreement_mm(int kinect, const Camera& camera, std::size_t* worst_frame) const {
  double worst = 0.0;
  for (std::size_t i = 0; i < frames_; ++i)
    for (int j = 0; j < kNyuJointCount; ++j) {
      const double e = (camera.uvd_to_xyz(uvd(kinect, i, j)) - xyz_mm(kinect, i, j)).norm();
      if (e > worst) {
        worst = e;
        if (worst_frame) *worst_frame = i;
      }
    }
  return worst;
}

}  // namespace hf::datasets
