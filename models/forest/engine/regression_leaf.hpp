#pragma once
// The leaf model of a regression tree: the mean of the targets that reached the leaf (its
// prediction) and their spread, the per-dimension standard deviation (how well those targets
// agree, for a problem that weights or filters the votes of its leaves).
#include "datasets/core/error.hpp"
#include "models/forest/engine/regression_statistics.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace hf::forest {

template <std::size_t D>
struct RegressionLeaf {
  std::array<float, D> mean{};
  std::array<float, D> spread{};  // population standard deviation per dimension
  bool operator==(const RegressionLeaf&) const = default;
};

// The leaf model of the samples of `s`; a leaf without samples has no mean.
template <std::size_t D>
RegressionLeaf<D> regression_leaf(const RegressionStatistics<D>& s) {
  if (s.sample_count() == 0) throw core::Error("regression leaf: no samples reached the leaf");
  RegressionLeaf<D> leaf;
  for (std::size_t d = 0; d < D; ++d) {
    leaf.mean[d] = static_cast<float>(s.mean(d));
    leaf.spread[d] = static_cast<float>(std::sqrt(s.variance(d)));
  }
  return leaf;
}

}  // namespace hf::forest
