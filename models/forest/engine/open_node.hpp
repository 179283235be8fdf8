#pragma once
// The trainer's frontier: the nodes of one depth that are not yet split or made leaves. A node owns
// the range [begin, end) of the sample index array, which the partition of its parent made.
#include "models/forest/engine/trained_tree.hpp"
#include "models/forest/engine/training_context.hpp"
#include "models/forest/engine/tree_table.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hf::forest::detail {

// Loops with less work than this (sample evaluations or so) run on the calling thread: a parallel
// region costs a barrier, which on a loaded machine can wait a whole scheduler time slice. Which
// thread runs what never changes the result.
inline constexpr std::size_t kParallelWork = std::size_t{1} << 15;

template <typename Stats>
struct OpenNode {
  NodeRef parent = -1;  // split node whose child this is (-1: the root)
  bool is_left = false;
  std::uint32_t begin = 0, end = 0;
  std::uint64_t id = 0;  // names the node's random streams
  Stats stats;

  std::uint32_t size() const { return end - begin; }
};

// The root: all samples, statistics accumulated in sample order.
template <TrainingContext C>
OpenNode<typename C::Statistics> root_node(const C& ctx, const std::vector<std::uint32_t>& samples) {
  OpenNode<typename C::Statistics> root;
  root.end = static_cast<std::uint32_t>(samples.size());
  root.stats = ctx.empty_statistics();
  for (std::uint32_t s : samples) ctx.accumulate(root.stats, s);
  return root;
}

// The metrics of a depth that can be known before it is split: its nodes, samples and impurity.
template <TrainingContext C>
LevelMetrics open_level_metrics(const C& ctx, const std::vector<OpenNode<typename C::Statistics>>& frontier, int depth) {
  LevelMetrics level;
  level.depth = depth;
  level.nodes = frontier.size();
  double impurity_sum = 0;
  for (const auto& n : frontier) {
    level.samples += n.size();
    impurity_sum += ctx.impurity(n.stats) * static_cast<double>(n.size());
  }
  level.mean_impurity = level.samples ? impurity_sum / static_cast<double>(level.samples) : 0.0;
  return level;
}

}  // namespace hf::forest::detail
