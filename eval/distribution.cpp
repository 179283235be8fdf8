#include "eval/distribution.hpp"

#include "eval/percentile.hpp"

#include <algorithm>

namespace hf::eval {

Distribution Distribution::of(std::vector<double> v) {
  Distribution d;
  d.count = v.size();
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  d.p10 = eval::percentile_of_sorted(v, 0.10);
  d.p25 = eval::percentile_of_sorted(v, 0.25);
  d.p50 = eval::percentile_of_sorted(v, 0.50);
  d.p75 = eval::percentile_of_sorted(v, 0.75);
  d.p90 = eval::percentile_of_sorted(v, 0.90);
  double sum = 0;
  for (double x : v) sum += x;
  d.mean = sum / static_cast<double>(v.size());
  return d;
}

nlohmann::json Distribution::to_json() const {
  return {{"count", count}, {"p10", p10}, {"p25", p25}, {"median", p50}, {"p75", p75}, {"p90", p90}, {"mean", mean}};
}

}  // namespace hf::eval
