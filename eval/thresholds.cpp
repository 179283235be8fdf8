#include "eval/thresholds.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::eval {

void ThresholdRange::check(std::string_view where) const {
  if (!(step_mm > 0 && step_mm <= kMaxThresholdMm) || !std::isfinite(min_mm) || !std::isfinite(max_mm) || max_mm < min_mm ||
      min_mm < 0 || max_mm > kMaxThresholdMm)
    throw core::Error(fmt::format("{}: thresholds need 0 <= min_mm <= max_mm <= {} and step_mm in (0, {}] (got {}, {}, {})",
                                  where, kMaxThresholdMm, kMaxThresholdMm, min_mm, max_mm, step_mm));
  if ((max_mm - min_mm) / step_mm > 1e6)
    throw core::Error(fmt::format("{}: more than a million thresholds ({} to {} in steps of {} mm)", where, min_mm, max_mm,
                            step_mm));
}

std::vector<double> ThresholdRange::values_mm() const {
  std::vector<double> out;
  // Index-based, so that 0.1 mm steps do not accumulate rounding; the end is included when it is
  // within a millionth of a step of the grid.
  const auto n = static_cast<long>(std::floor((max_mm - min_mm) / step_mm + 1e-6));
  for (long i = 0; i <= n; ++i) out.push_back(min_mm + static_cast<double>(i) * step_mm);
  return out;
}

}  // namespace hf::eval
