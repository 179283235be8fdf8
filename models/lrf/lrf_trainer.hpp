#pragma once
// Grows a Latent Regression Forest, Algorithm 1 of the LRF paper (Tang et al. 2014, §4.2):
//   1. per tree, a bootstrap bag of frames (bag_fraction × frame count, with replacement, from the
//      stream (seed, tree, kBagging));
//   2. per stage (non-leaf LTM vertex i at depth d): samples at the vertex's position in the frames of
//      the bag in subsets S_0 … S_d (plus jittered copies), 6-D targets (the two children's offsets);
//      one engine run with Eq. 5 features and the Eq. 6 gain; a node whose best gain is under
//      division_gain_mm2 (paper: (10 mm)²), or that is too small or too deep, becomes a division node
//      holding the mean of its samples' child offsets;
//   3. the error regressor: the bag's frames of S_{d+1} walk the stage; below every division node
//      reached by at least error_min_samples of them, error_layers more split layers are grown on
//      them with the residual offsets (target − the division's mean) as targets, minimising the
//      residual variance (cascaded regression, Dollár et al. 2010), and their leaves become division
//      nodes holding the division's mean plus their mean residual.
// The stages of all trees train in one parallel loop; every draw is keyed by (seed, tree, vertex,
// node) and the engine's merges run in a fixed order, so the forest is the same on any thread count.
#include "models/lrf/lrf_forest.hpp"
#include "models/lrf/lrf_training_set.hpp"

namespace hf::lrf {

struct LrfTrainingReport {
  std::size_t frames = 0, stage_samples = 0, validation_samples = 0;
  std::size_t split_nodes = 0, error_split_nodes = 0, division_nodes = 0;
};

// D for an LTM and the settings: staging.subsets, or (0) the LTM's stage levels + 1.
int subset_count(const latent_tree::LatentTreeModel& ltm, const LrfSettings& settings);

// Throws hf::core::Error for an empty set or a set whose joints are not the LTM's.
LrfForest train_lrf(const LrfTrainingSet& set, const latent_tree::LatentTreeModel& ltm, const LrfSettings& settings,
                    LrfTrainingReport* report = nullptr);

}  // namespace hf::lrf
