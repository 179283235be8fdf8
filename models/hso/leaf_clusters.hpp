#pragma once
// The leaf model of an HSO forest (Tang et al. 2015, §3.2): the training samples that reached a leaf
// are grouped by mean shift over their child offsets ζ (a Gaussian kernel of `bandwidth_mm`,
//   x ← Σ_i k_i ζ_i / Σ_i k_i,  k_i = exp(−|x − ζ_i|² / b²),
// started from up to `seeds` samples spread over the leaf; modes closer than the bandwidth merge),
// every sample joins its nearest mode, and each cluster keeps its share of the leaf's samples, the
// mean of its ζ and a Gaussian over its partial poses θ (per-dimension mean and standard deviation;
// a quaternion's mean is the sign-consistent average, quaternion_average.hpp, and its spread is
// taken after the members are flipped to the mean's side). The `max_clusters` largest are kept and
// their weights renormalised, so a leaf is a small mixture to sample partial poses from.
#include <cstddef>
#include <span>
#include <vector>

namespace hf::hso {

struct LeafClustering {
  double bandwidth_mm = 10;
  int max_clusters = 3;
  int seeds = 24;
  int max_iterations = 20;
};

struct LeafCluster {
  float weight = 0;               // share of the leaf's kept samples, the kept clusters sum to 1
  std::vector<float> zeta_mm;     // mean child offsets (zeta_dims)
  std::vector<float> theta_mean;  // θ mean (theta_dims)
  std::vector<float> theta_std;   // θ standard deviation per dimension
};

// `zeta_mm`: n × zeta_dims, `theta`: n × theta_dims (row per sample, n ≥ 1). `quaternion_theta`: θ's
// first four dimensions are a unit quaternion (w, x, y, z). Clusters come largest first (ties: the
// earlier mode). Deterministic: depends on the samples' order only.
std::vector<LeafCluster> cluster_leaf(std::span<const float> zeta_mm, std::span<const float> theta, int zeta_dims, int theta_dims,
                                      bool quaternion_theta, const LeafClustering& settings);

}  // namespace hf::hso
