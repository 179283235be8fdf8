#include "eval/error_statistics.hpp"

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
  const std::size_t mid = finite.size() / 2;
  std::nth_element(finite.begin(), finite.begin() + mid, finite.end());
  const double upper = finite[mid];
  if (finite.size() % 2 == 1) {
    s.median_mm = upper;
  } else {
    const double lower = *std::max_element(finite.begin(), finite.begin() + mid);
    s.median_mm = 0.5 * (lower + upper);
  }
  s.max_mm = *std::max_element(finite.begin(), finite.end());
  return s;
}

}  // namespace hf::eval
