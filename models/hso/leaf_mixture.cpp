#include "models/hso/leaf_mixture.hpp"

#include "models/pose_regression/centred_depth_feature.hpp"

#include <algorithm>

namespace hf::hso {

void mixture_at(const PartialPoseForest& forest, const ObservedFrame& frame, const Eigen::Vector3d& pl_mm, LeafMixture& out) {
  out.cluster.clear();
  out.cumulative_weight.clear();
  const Eigen::Vector3d uvd = frame.camera.xyz_to_uvd(pl_mm);
  const pose_regression::FeatureCentre centre = pose_regression::feature_centre(uvd.head<2>(), std::max(1.0, pl_mm.z()), frame.ratios);
  const float per_tree = 1.0f / static_cast<float>(forest.trees.size());
  float running = 0;
  for (std::size_t t = 0; t < forest.trees.size(); ++t) {
    const std::int32_t local = forest.trees[t].find_leaf([&](const forest::DepthDifferenceFeature& f) {
      return pose_regression::centred_depth_difference_mm(f, frame.probes, centre);
    });
    const std::size_t leaf = static_cast<std::size_t>(forest.leaf_offset[t] + local);
    for (std::int32_t c = forest.leaf_first_cluster[leaf]; c < forest.leaf_first_cluster[leaf + 1]; ++c) {
      running += per_tree * forest.cluster_weight[c];
      out.cluster.push_back(c);
      out.cumulative_weight.push_back(running);
    }
  }
}

void draw_theta(const PartialPoseForest& forest, const LeafMixture& mixture, core::RandomStream& rng, std::array<double, kMaxThetaDims>& theta) {
  const float r = static_cast<float>(rng.uniform()) * mixture.cumulative_weight.back();
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(mixture.cumulative_weight.begin(), mixture.cumulative_weight.end(), r) - mixture.cumulative_weight.begin()),
      mixture.cluster.size() - 1);
  const std::size_t row = static_cast<std::size_t>(mixture.cluster[k]) * forest.theta_dims;
  for (int d = 0; d < forest.theta_dims; ++d)
    theta[d] = forest.cluster_theta_mean[row + d] + forest.cluster_theta_std[row + d] * rng.fast_normal();
}

}  // namespace hf::hso
