#pragma once
// The thresholds of a success curve: min_mm, min_mm + step_mm, ... up to max_mm inclusive
// (default 0-80 mm in 1 mm steps, the range every ICVL/NYU comparison plots).
#include <string_view>
#include <vector>

namespace hf::eval {

struct ThresholdRange {
  double min_mm = 0.0;
  double max_mm = 80.0;
  double step_mm = 1.0;
  // Throws hf::core::Error (naming `where`) when step <= 0 or max < min.
  void check(std::string_view where) const;
  std::vector<double> values_mm() const;
};

}  // namespace hf::eval
