#pragma once
// Grows HSO's 12 forests, one per partial pose, in the order of the table (partial_poses.hpp). Per
// forest and tree: a bootstrap bag of images (bag_fraction × images, with replacement, stream (seed,
// 1000 p + t, kBagging)), all their samples of that partial pose, one engine run (Eq. 6 gain over
// Eq. 5 features), then every bagged sample walks the finished tree and each leaf's samples become
// its mixture (leaf_clusters.hpp: mean shift of ζ, a Gaussian over θ per cluster). Node draws are
// keyed by (seed, tree index, node), leaves are clustered independently and appended in leaf
// order, so the same seed gives the same model on any thread count.
#include "datasets/core/progress.hpp"
#include "models/hso/hso_model.hpp"
#include "models/hso/hso_training_set.hpp"

namespace hf::hso {

// Throws hf::core::Error for a training set without images.
HsoModel train_hso_model(const HsoTrainingSet& set, const HsoSettings& settings, core::Progress* progress = nullptr);

}  // namespace hf::hso
