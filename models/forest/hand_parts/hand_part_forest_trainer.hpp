#pragma once
// Grows the per-pixel hand-part forest: per tree, a bootstrap bag of images (bag_fraction × frame
// count, drawn with replacement from the stream (seed, tree)), all their sampled pixels, one
// engine run (tree_trainer.hpp), and leaves turned into class posteriors — class-weighted when
// pixels.balance_classes, so that P(c | leaf) is the posterior under a uniform class prior.
// Finally the part-to-joint regressor is fitted on the training frames' part centres. The forest
// records the training set's camera, the one its probe offsets are pixel·metres of.
#include "datasets/core/progress.hpp"
#include "models/forest/hand_parts/hand_part_forest.hpp"
#include "models/forest/hand_parts/pixel_training_set.hpp"

#include <cstdint>
#include <vector>

namespace hf::forest {

struct RdfTrainingReport {
  std::size_t images = 0, samples = 0;
  std::vector<std::uint64_t> class_counts;
  std::size_t training_set_bytes = 0;   // probe images + sample arrays
  std::size_t peak_working_bytes = 0;   // largest engine working set of one tree
  std::size_t model_bytes = 0;
};

TreeTrainerSettings tree_trainer_settings(const RdfSettings& s);

// `progress` (optional) is ticked once per tree level.
HandPartForest train_hand_part_forest(const PixelTrainingSet& set, const RdfSettings& settings,
                                      RdfTrainingReport* report = nullptr, core::Progress* progress = nullptr);

}  // namespace hf::forest
