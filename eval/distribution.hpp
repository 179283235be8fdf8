#pragma once
// Percentiles of a measured quantity (eval/percentile.hpp: linear interpolation between the
// closest ranks), for the error analysis and the measured defaults of the keypoint model.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::eval {

struct Distribution {
  std::size_t count = 0;
  double p10 = 0, p25 = 0, p50 = 0, p75 = 0, p90 = 0, mean = 0;
  static Distribution of(std::vector<double> values);
  nlohmann::json to_json() const;
};

}  // namespace hf::eval
