#pragma once
// `hf-train bench`: our hand-part forest against OpenCV's cv::ml::RTrees on the same pixel
// samples, in one run, so that the ratios come from the same machine state.
//   - training: our forest (K candidate features drawn per node) against RTrees fed a precomputed
//     matrix of K random depth-difference features (active variables per node = K), same depth,
//     same trees, same minimum node size; the time of computing the matrix is reported apart.
//     Both train on one thread; wall-clock and process CPU seconds are reported (the machine is
//     shared, CPU time counts only the bench's own work), the ratio is taken on CPU time;
//   - accuracy of both on held-out pixels (mean per-class and overall);
//   - model file sizes (ours HDF5; OpenCV's own YAML, plus the K feature definitions it needs);
//   - heap bytes held after loading each model (mallinfo2 before/after);
//   - inference throughput of our forest in pixel-tree evaluations per second on one core, and the
//     time to label 1,000 points with a forest of 3 trees of depth 20 (one core), batched per image
//     (HandPartForest::posteriors) and, as the reference, one pixel at a time.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::train {

struct RdfBenchmarkSettings {
  std::filesystem::path train_pack, test_pack;
  int trees = 1;
  int max_depth = 12;
  int features = 100;           // candidate features per node (ours) = matrix columns (OpenCV)
  int pixels_per_image = 300;
  int min_samples_to_split = 20;
  // Ours: nodes with more samples score their candidate splits on this many random ones and then
  // partition all (Shotton et al. 2011); 0 scores on all. RTrees always scores on all.
  int max_scoring_samples = 10000;
  double offset_radius_px_m = 27.5;  // as forest::RdfSettings
  double unary_fraction = 0.5;        // share of v = 0 features, in both forests' feature families
  int latency_trees = 3, latency_depth = 20, latency_points = 1000, latency_repeats = 50;
  std::uint64_t seed = 1;
  std::filesystem::path scratch_dir = std::filesystem::temp_directory_path();
};

// The figures, with self-explaining keys; table() formats them for people.
nlohmann::json run_rdf_benchmark(const RdfBenchmarkSettings& settings);
std::string rdf_benchmark_table(const nlohmann::json& result);

}  // namespace hf::train
