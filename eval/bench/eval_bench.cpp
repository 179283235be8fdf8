#include "eval/bench/eval_bench.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/random_stream.hpp"
#include "eval/method_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>

namespace hf::eval {

namespace {
// NYU-like ground truth (two sequences, as the test set's two subjects) and predictions with
// per-method Gaussian noise, a few missing joints, and one method per seed stream.
datasets::PoseSet synthetic_ground_truth(std::size_t frames, core::FrameRandomStream& rng) {
  datasets::PoseSet gt;
  gt.joint_set = "nyu14";
  gt.resize(frames, 14);
  for (std::size_t f = 0; f < frames; ++f) {
    const double z = rng.normal(800.0, 80.0);
    for (int j = 0; j < 14; ++j) {
      double* p = gt.xyz_mm.data() + (f * 14 + j) * 3;
      p[0] = rng.normal(0.0, 40.0);
      p[1] = rng.normal(0.0, 40.0);
      p[2] = z + 0.5 * rng.normal(0.0, 40.0);
      gt.valid[f * 14 + j] = 1;
    }
    gt.frame_ids[f] = fmt::format("depth_1_{:07d}.png", f + 1);
    gt.sequences[f] = f < 2440 ? "subject_1" : "subject_2";
  }
  return gt;
}

datasets::PoseSet noisy_prediction(const datasets::PoseSet& gt, double sigma_mm, core::FrameRandomStream& rng) {
  datasets::PoseSet p = gt;
  for (double& v : p.xyz_mm) v += rng.normal(0.0, sigma_mm);
  for (auto& v : p.valid) v = rng.bernoulli(0.001) ? 0 : 1;  // a missing joint now and then
  return p;
}
}  // namespace

EvalBenchmarkResult run_eval_benchmark(const EvalBenchmarkOptions& options) {
  if (options.frames == 0 || options.methods <= 0 || options.repeats <= 0)
    throw core::Error("bench: frames, methods and repeats must be positive");
  core::FrameRandomStream rng(options.seed, 0);
  const datasets::PoseSet gt = synthetic_ground_truth(options.frames, rng);
  std::vector<datasets::PoseSet> preds;
  for (int m = 0; m < options.methods; ++m) preds.push_back(noisy_prediction(gt, 5.0 + 3.0 * m, rng));
  const FrameRange all{0, options.frames};
  EvalBenchmarkResult r;
  r.options = options;
  std::vector<double> seconds;
  for (int rep = 0; rep < options.repeats; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    double checksum = 0;
    for (int m = 0; m < options.methods; ++m)
      checksum += evaluate_method(fmt::format("method_{}", m), "synthetic", gt, all, preds[m], {}).frame_mean_error.mean_mm;
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    r.checksum_mean_error_mm = checksum;
  }
  std::sort(seconds.begin(), seconds.end());
  r.best_seconds = seconds.front();
  r.median_seconds = seconds[seconds.size() / 2];
  return r;
}

nlohmann::json to_json(const EvalBenchmarkResult& r) {
  return {{"frames", r.options.frames},
          {"joints", r.joints},
          {"methods", r.options.methods},
          {"repeats", r.options.repeats},
          {"seed", r.options.seed},
          {"best_seconds", r.best_seconds},
          {"median_seconds", r.median_seconds},
          {"checksum_mean_error_mm", r.checksum_mean_error_mm}};
}

}  // namespace hf::eval
