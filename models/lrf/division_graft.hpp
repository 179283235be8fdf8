#pragma once
// The error regressor's layers below division nodes (Algorithm 1): a stage's table with, in place of
// some of its division nodes (leaves), small trees of split nodes whose own leaves become the new
// division nodes. The grafted split nodes are appended after the stage's own (so every child
// reference still points forward); the division nodes are renumbered in the order of the old ones,
// a grafted one giving way to its sub-tree's leaves in their order.
#include "models/lrf/lrf_forest.hpp"

#include <vector>

namespace hf::lrf {

struct DivisionGraft {
  std::int32_t division = 0;  // the stage's division node (leaf) it replaces
  forest::TreeTable<forest::DepthDifferenceFeature> layers;
  std::vector<float> division_mm;  // [layers.leaf_count, 6]: the corrected offsets of its leaves
};

// Replaces stage.table's leaves named by `grafts` (ascending, distinct) by their layers; throws
// hf::core::Error when a graft names no leaf of the table or its offsets do not fit its leaves.
void graft_divisions(LrfStage& stage, const std::vector<DivisionGraft>& grafts);

}  // namespace hf::lrf
