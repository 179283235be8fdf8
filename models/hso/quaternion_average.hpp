#pragma once
// The mean of unit quaternions of one leaf cluster (HSO layer 2, the global rotation). q and −q are
// the same rotation, so a plain component mean of a cluster straddling the w = 0 hemisphere border
// cancels out; each quaternion is first flipped into the hemisphere of a reference (q · r ≥ 0), then
// the components are averaged and normalised. The reference is the first quaternion, and the flip is
// repeated once against that first mean, so the result does not depend on which member came first.
// (For clustered rotations this is the first-order approximation of the eigenvector method of
// Markley et al. 2007.)
#include <Eigen/Geometry>
#include <span>
#include <vector>

namespace hf::hso {

// `quaternions` must not be empty; the result is a unit quaternion with w ≥ 0.
Eigen::Quaterniond average_quaternions(std::span<const Eigen::Quaterniond> quaternions);
// The members flipped into the hemisphere of `mean` (for their spread about it).
std::vector<Eigen::Quaterniond> aligned_to(std::span<const Eigen::Quaterniond> quaternions, const Eigen::Quaterniond& mean);

}  // namespace hf::hso
