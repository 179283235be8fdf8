#include "eval/percentile.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::eval {

double percentile_of_sorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) throw core::Error("percentile of no values");
  if (!(q >= 0.0 && q <= 1.0)) throw core::Error(fmt::format("percentile {} is outside [0, 1]", q));
  const double h = q * static_cast<double>(sorted.size() - 1);
  const double below = std::floor(h);
  const std::size_t lo = static_cast<std::size_t>(below);
  const double t = h - below;
  if (t == 0.0) return sorted[lo];  // on a rank: that value itself (h < n - 1 whenever t > 0)
  return (1.0 - t) * sorted[lo] + t * sorted[lo + 1];
}

}  // namespace hf::eval
