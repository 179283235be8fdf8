#pragma once
// The mixture a partial pose's forest gives at an evaluation point p_l (Tang et al. 2015, §3.2–3.3):
// each tree is walked with Eq. 5 features centred at p_l's projection and normalised by p_l's depth;
// the clusters of the leaves reached, each weighted by its share of its leaf over the tree count,
// form one mixture; a sample picks a cluster by weight and draws θ from its Gaussian.
#include "datasets/core/random_stream.hpp"
#include "models/hso/hso_model.hpp"
#include "models/hso/observed_frame.hpp"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace hf::hso {

struct LeafMixture {
  std::vector<std::int32_t> cluster;   // rows of the forest's cluster tables
  std::vector<float> cumulative_weight;  // running sum of the weights, the last one 1 (up to rounding)
};

// The mixture of `forest` at `pl_mm` in `frame` (reuses `out`'s storage).
void mixture_at(const PartialPoseForest& forest, const ObservedFrame& frame, const Eigen::Vector3d& pl_mm, LeafMixture& out);
// One θ drawn from `mixture` (theta_dims values written into `theta`).
void draw_theta(const PartialPoseForest& forest, const LeafMixture& mixture, core::RandomStream& rng, std::array<double, kMaxThetaDims>& theta);

}  // namespace hf::hso
