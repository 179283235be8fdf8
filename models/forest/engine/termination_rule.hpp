#pragma once
// When a node stops growing and becomes a leaf: the stop rules of the classic RDF papers
// (Shotton et al. 2011; Keskin et al. 2012) — a maximum depth, a minimum number of samples to
// attempt a split, a minimum number of samples in each child, and a minimum gain.
#include <cstdint>

namespace hf::forest {

struct TerminationRule {
  int max_depth = 20;                       // the root has depth 0; nodes at max_depth are leaves
  std::uint64_t min_samples_to_split = 20;  // fewer samples: leaf
  std::uint64_t min_samples_per_child = 1;  // splits leaving fewer samples in a child are rejected
  double min_gain = 1e-6;                   // best gain below this: leaf

  bool stop_before_split(int depth, std::uint64_t samples) const {
    return depth >= max_depth || samples < min_samples_to_split;
  }
  bool accept(double gain, std::uint64_t left, std::uint64_t right) const {
    return gain >= min_gain && left >= min_samples_per_child && right >= min_samples_per_child;
  }
};

}  // namespace hf::forest
