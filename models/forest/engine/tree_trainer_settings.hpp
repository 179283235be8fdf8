#pragma once
// The knobs of the level-wise trainer (tree_trainer.hpp): how many candidates a node draws, how
// many samples it scores them on, and how the scoring work is cut into jobs and batches.
#include "models/forest/engine/termination_rule.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace hf::forest {

struct TreeTrainerSettings {
  TerminationRule stop;
  int candidate_features = 200;   // features drawn per node
  int candidate_thresholds = 10;  // thresholds tried per feature
  // Samples a node scores its candidates on (0: all of them); larger nodes score a random subset
  // of this size and then partition all their samples by the winning split.
  std::uint32_t max_scoring_samples = 0;
  std::uint32_t chunk_samples = 1024;  // samples per response block (a few images' worth)
  // Sample-candidate evaluations a job aims at: a node with more work is cut into several
  // candidate blocks, so that the top levels (one or few nodes) keep every thread busy.
  std::uint64_t evaluations_per_job = std::uint64_t{1} << 19;
  std::size_t max_jobs_per_batch = 4096;
  std::size_t max_bins_per_batch = std::size_t{1} << 18;  // bounds the bin memory of one batch
  std::uint64_t seed = 0;

  // What the trainer uses: at least one feature per node and one threshold per feature.
  int features_per_node() const { return std::max(1, candidate_features); }
  int thresholds_per_feature() const { return std::max(1, candidate_thresholds); }
};

}  // namespace hf::forest
