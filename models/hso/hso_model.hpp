#pragma once
// A trained HSO model (Tang et al. 2015): per partial pose (partial_poses.hpp) a regression forest
// whose splits are Eq. 5 depth differences at p_l's projection and whose leaves are small mixtures
// (leaf_clusters.hpp): per cluster a weight, the mean child offsets ζ and a diagonal Gaussian over
// the partial pose θ. Flat tables, shared by the trees of one forest; tree t owns the leaf rows
// leaf_offset[t] .. + trees[t].leaf_count and leaf l's clusters are rows
// [leaf_first_cluster[l], leaf_first_cluster[l + 1]) of the cluster tables.
#include "datasets/camera.hpp"
#include "datasets/core/provenance.hpp"
#include "models/forest/engine/trained_tree.hpp"
#include "models/forest/engine/tree_table.hpp"
#include "models/forest/hand_parts/depth_difference_feature.hpp"
#include "models/forest/hand_parts/probe_ratios.hpp"
#include "models/hso/hso_settings.hpp"
#include "models/hso/partial_poses.hpp"

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::hso {

struct PartialPoseForest {
  int zeta_dims = 0, theta_dims = 0;
  std::vector<forest::TreeTable<forest::DepthDifferenceFeature>> trees;
  std::vector<std::int32_t> leaf_offset;         // per tree
  std::vector<std::int32_t> leaf_first_cluster;  // leaves + 1
  std::vector<float> cluster_weight;             // per cluster
  std::vector<float> cluster_zeta_mm;            // clusters × zeta_dims
  std::vector<float> cluster_theta_mean;         // clusters × theta_dims
  std::vector<float> cluster_theta_std;          // clusters × theta_dims
  std::vector<std::vector<forest::LevelMetrics>> levels;  // per tree and depth (impurity: tr(Σ) of ζ, mm²)

  std::size_t leaf_count() const { return leaf_first_cluster.empty() ? 0 : leaf_first_cluster.size() - 1; }
  std::size_t cluster_count() const { return cluster_weight.size(); }
};

struct HsoModel {
  HsoSettings settings;
  datasets::Camera training_camera;  // the camera the probe offsets are pixel·metres of
  std::array<PartialPoseForest, kPartialPoseCount> forests;
  core::Provenance provenance;
  nlohmann::json training_data = nlohmann::json::object();

  forest::ProbeRatios probe_ratios_for(const datasets::Camera& frame) const { return forest::probe_ratios(frame, training_camera); }
};

}  // namespace hf::hso
