#pragma once
// The statistics aggregator of regression forests: for a set S of D-dimensional real targets y,
// the count |S| and per dimension the sum and the sum of squares, from which the mean and the
// per-dimension variance follow (and so the trace of the covariance, whose reduction is the split
// gain: covariance_trace_gain.hpp). Sums are doubles: the trainer accumulates and merges them in an
// order fixed by the samples and bins, so a tree is the same on any thread count. There is no
// subtract(): parent - left of floating sums is not the sums of the right-hand samples (a pure
// child would keep a rounding residue of variance), so the trainer's sweep takes suffix merges.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace hf::forest {

template <std::size_t D>
class RegressionStatistics {
 public:
  static_assert(D >= 1, "regression targets have at least one dimension");
  static constexpr std::size_t kDimensions = D;

  void add(std::span<const float, D> y) {
    for (std::size_t d = 0; d < D; ++d) {
      const double v = y[d];
      sum_[d] += v;
      sum_of_squares_[d] += v * v;
    }
    ++count_;
  }
  void merge(const RegressionStatistics& o) {
    for (std::size_t d = 0; d < D; ++d) {
      sum_[d] += o.sum_[d];
      sum_of_squares_[d] += o.sum_of_squares_[d];
    }
    count_ += o.count_;
  }
  void clear() { *this = RegressionStatistics{}; }

  std::uint64_t sample_count() const { return count_; }
  double sum(std::size_t d) const { return sum_[d]; }
  double sum_of_squares(std::size_t d) const { return sum_of_squares_[d]; }
  // Mean and (population, 1/|S|) variance of dimension d; 0 for an empty set. The variance is
  // E[y^2] - E[y]^2, clamped at 0 against the rounding of a constant dimension.
  double mean(std::size_t d) const { return count_ ? sum_[d] / static_cast<double>(count_) : 0.0; }
  double variance(std::size_t d) const {
    if (!count_) return 0.0;
    const double m = mean(d), v = sum_of_squares_[d] / static_cast<double>(count_) - m * m;
    return v > 0 ? v : 0.0;
  }
  bool operator==(const RegressionStatistics&) const = default;

 private:
  std::array<double, D> sum_{}, sum_of_squares_{};
  std::uint64_t count_ = 0;
};

}  // namespace hf::forest
