#include "datasets/uvd_joints.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>

namespace hf::datasets {

JointPositions joints_from_uvd(std::span<const double> uvd, const Camera& camera) {
  if (uvd.size() % 3 != 0) throw core::Error(fmt::format("uvd label holds {} values, not a multiple of 3", uvd.size()));
  JointPositions joints(static_cast<int>(uvd.size() / 3));
  for (int j = 0; j < joints.size(); ++j) {
    const Eigen::Vector3d p(uvd[3 * j], uvd[3 * j + 1], uvd[3 * j + 2]);
    if (p.z() > 0) joints.set(j, camera.uvd_to_xyz(p));
  }
  return joints;
}

}  // namespace hf::datasets
