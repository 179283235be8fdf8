#pragma once
// Success curves: the fraction of samples whose error is <= t, for each threshold t. Which sample
// gives the curve its meaning:
//   - per frame, its largest joint error: the "worst case" curve of the Latent Regression Forest
//     paper (Tang et al., CVPR 2014, Fig. 7), the strictest of the three;
//   - per frame, its mean joint error;
//   - every evaluated joint on its own.
// A failed sample (+inf: a missing or NaN prediction) counts in the denominator and never succeeds.
// NaN samples (nothing to evaluate) are left out of the denominator.
#include "eval/thresholds.hpp"

#include <span>
#include <vector>

namespace hf::eval {

struct SuccessCurve {
  std::vector<double> thresholds_mm;
  std::vector<double> fraction;  // in [0, 1], one per threshold
  // Area under the curve over [first, last threshold] by the trapezoid rule, divided by the
  // threshold span: 1 means every sample succeeds already at the first threshold. With a single
  // threshold it is that threshold's fraction.
  double area_under_curve = 0.0;
  std::size_t sample_count = 0;  // the denominator
  // Fraction at threshold t, interpolated linearly between grid points (t must be within range).
  double fraction_at(double threshold_mm) const;
};

SuccessCurve success_curve(std::span<const double> errors_mm, const std::vector<double>& thresholds_mm);

}  // namespace hf::eval
