#pragma once
// `hf-eval bench`: times the evaluation itself (every per-joint error, statistic, the three success
// curves, per-frame and per-sequence figures) on seeded synthetic poses of NYU's size: 8,252 frames
// x 14 joints x 5 methods. Plots and file reading are not part of it.
#include <cstdint>
#include <nlohmann/json.hpp>

namespace hf::eval {

struct EvalBenchmarkOptions {
  std::size_t frames = 8252;
  int methods = 5;
  int repeats = 5;
  std::uint64_t seed = 1;
};

struct EvalBenchmarkResult {
  EvalBenchmarkOptions options;
  int joints = 14;
  double best_seconds = 0;    // fastest of the repeats, all methods together
  double median_seconds = 0;
  double checksum_mean_error_mm = 0;  // sum of the methods' mean errors: proves the work was done
};

EvalBenchmarkResult run_eval_benchmark(const EvalBenchmarkOptions& options);
nlohmann::json to_json(const EvalBenchmarkResult& r);

}  // namespace hf::eval
