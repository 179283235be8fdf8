#include "eval/error_statistics.hpp"

#include "eval/percentile.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hf::eval {

ErrorStatistics error_statistics(std::span<const double> errors_mm) {
  ErrorStatistics s;
  std::vector<double> finite;
  finite.reserve(errors_mm.size());
  for (double e : errors_mm) {
    if (std::isnan(e)) continue;
    if (std::isinf(e)) {
      ++s.failed;
      continue;
    }
    finite.push_back(e);
  }
  s.count = finite.size();
  if (finite.empty()) return s;
  // Summed in order: the same inputs give the same bits, whatever the thread count elsewhere.
  double sum = 0;
  for (double e : finite) sum += e;
  s.mean_mm = sum / static_cast<double>(s.count);
  double sq = 0;
  for (double e : finite) sq += (e - s.mean_mm) * (e - s.mean_mm);
  s.std_mm = std::sqrt(sq / static_cast<double>(s.count));
  std::sort(finite.begin(), finite.end());
  s.median_mm = percentile_of_sorted(finite, 0.5);
  s.max_mm = finite.back();
  return s;
}

}  // namespace hf::eval
