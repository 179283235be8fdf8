#pragma once
// The thresholds of a success curve: min_mm, min_mm + step_mm, ... up to max_mm inclusive
// (default 0-80 mm in 1 mm steps, the range every ICVL/NYU comparison plots).
#include <string_view>
#include <vector>

namespace hf::eval {

// Success thresholds lie in [0, 1 m]: a joint a metre off is a failure at any threshold anyone plots.
inline constexpr double kMaxThresholdMm = 1000.0;

struct ThresholdRange {
  double min_mm = 0.0;
  double max_mm = 80.0;
  double step_mm = 1.0;
  // Throws hf::core::Error (naming `where`) unless 0 <= min <= max <= kMaxThresholdMm and step in (0, kMaxThresholdMm].
  void check(std::string_view where) const;
  std::vector<double> values_mm() const;
};

}  // namespace hf::eval
