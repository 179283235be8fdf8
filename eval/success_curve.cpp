#include "eval/success_curve.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hf::eval {

SuccessCurve success_curve(std::span<const double> errors_mm, const std::vector<double>& thresholds_mm) {
  SuccessCurve c;
  c.thresholds_mm = thresholds_mm;
  // Sorting once makes every threshold a binary search: O(n log n + T log n) instead of O(n T).
  std::vector<double> sorted;
  sorted.reserve(errors_mm.size());
  for (double e : errors_mm)
    if (!std::isnan(e)) sorted.push_back(e);
  std::sort(sorted.begin(), sorted.end());
  c.sample_count = sorted.size();
  c.fraction.resize(thresholds_mm.size(), 0.0);
  if (!sorted.empty())
    for (std::size_t i = 0; i < thresholds_mm.size(); ++i) {
      const auto ok = std::upper_bound(sorted.begin(), sorted.end(), thresholds_mm[i]) - sorted.begin();
      c.fraction[i] = static_cast<double>(ok) / static_cast<double>(sorted.size());
    }
  if (thresholds_mm.size() == 1) {
    c.area_under_curve = c.fraction[0];
  } else if (thresholds_mm.size() > 1) {
    double area = 0;
    for (std::size_t i = 1; i < thresholds_mm.size(); ++i)
      area += 0.5 * (c.fraction[i] + c.fraction[i - 1]) * (thresholds_mm[i] - thresholds_mm[i - 1]);
    c.area_under_curve = area / (thresholds_mm.back() - thresholds_mm.front());
  }
  return c;
}

double SuccessCurve::fraction_at(double t) const {
  if (thresholds_mm.empty() || t < thresholds_mm.front() || t > thresholds_mm.back())
    throw core::Error(fmt::format("threshold {} mm is outside the curve's range", t));
  const auto it = std::lower_bound(thresholds_mm.begin(), thresholds_mm.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - thresholds_mm.begin());
  if (thresholds_mm[i] == t || i == 0) return fraction[i];
  const double a = (t - thresholds_mm[i - 1]) / (thresholds_mm[i] - thresholds_mm[i - 1]);
  return (1 - a) * fraction[i - 1] + a * fraction[i];
}

}  // namespace hf::eval
