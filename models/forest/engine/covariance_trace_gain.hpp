#pragma once
// The regression split objective: the reduction of the trace of the covariance of the targets,
//   G = tr(Σ_S) - sum_{c in {L, R}} |S_c| / |S| tr(Σ_{S_c}),  tr(Σ) = sum_d Var(y_d)
// (the holistic regression forest's Eq. 1), the squared-error analogue of the information gain. By
// the law of total variance G = sum_c |S_c| / |S| |mean_c - mean_S|^2: >= 0 for any partition, 0
// when both children have the parent's mean, and all of tr(Σ_S) when both children are constant.
// Only the diagonal of Σ enters, so G is the sum of D one-dimensional gains.
#include "models/forest/engine/regression_statistics.hpp"

#include <cstddef>

namespace hf::forest {

// tr(Σ) of the targets of `s`: the impurity of a regression node.
template <std::size_t D>
double covariance_trace(const RegressionStatistics<D>& s) {
  double t = 0;
  for (std::size_t d = 0; d < D; ++d) t += s.variance(d);
  return t;
}

// Eq. 1 for `left` and `right` partitioning `parent`; 0 for an empty parent.
template <std::size_t D>
double covariance_trace_gain(const RegressionStatistics<D>& parent, const RegressionStatistics<D>& left,
                             const RegressionStatistics<D>& right) {
  const double n = static_cast<double>(parent.sample_count());
  if (n <= 0) return 0.0;
  return covariance_trace(parent) - static_cast<double>(left.sample_count()) / n * covariance_trace(left) -
         static_cast<double>(right.sample_count()) / n * covariance_trace(right);
}

}  // namespace hf::forest
