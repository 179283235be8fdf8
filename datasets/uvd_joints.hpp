#pragma once
// Joint labels given as (u px, v px, d mm) triples, lifted to xyz mm through a camera. A joint whose
// depth is not positive (all-zero label rows) is invalid.
#include "datasets/camera.hpp"
#include "datasets/joint_layout.hpp"

#include <span>

namespace hf::datasets {

JointPositions joints_from_uvd(std::span<const double> uvd, const Camera& camera);

}  // namespace hf::datasets
