#pragma once
// Mean, median and standard deviation of a set of errors. Failures (+inf, a missing prediction)
// cannot enter a mean; they are counted in `failed` and reported beside the figures, never
// silently dropped. NaN entries (nothing to evaluate) are ignored.
#include <cstddef>
#include <span>

namespace hf::eval {

struct ErrorStatistics {
  std::size_t count = 0;   // finite errors the figures are computed from
  std::size_t failed = 0;  // +inf entries (missing predictions)
  double mean_mm = 0.0;
  double median_mm = 0.0;  // of the finite errors (percentile.hpp: the mean of the middle pair for even counts)
  double std_mm = 0.0;     // population standard deviation (divide by count)
  double max_mm = 0.0;
};

ErrorStatistics error_statistics(std::span<const double> errors_mm);

}  // namespace hf::eval
