// hf-train: grow a model from dataset packs. Subcommands: rdf (the per-pixel hand-part forest),
// bench (our forest against OpenCV's RTrees on the same pixels).
#include "datasets/atomic_write.hpp"
#include "datasets/error.hpp"
#include "models/forest/rdf_settings.hpp"
#include "train/rdf_benchmark.hpp"
#include "train/rdf_training_run.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <optional>

int main(int argc, char** argv) {
  CLI::App app{"hf-train: grow a model from dataset packs (hf-label synth, hf-data convert)"};
  app.require_subcommand(1);

  CLI::App* rdf = app.add_subcommand("rdf", "the per-pixel hand-part random decision forest (Keskin et al. 2012)");
  hf::train::RdfTrainingJob job;
  std::string config, json_path;
  std::optional<int> trees, depth, features, pixels;
  std::optional<std::uint64_t> seed;
  rdf->add_option("--config", config, "TOML settings (see train/configs/rdf_default.toml); flags override it");
  rdf->add_option("--data", job.data, "training dataset pack(s) with part labels (repeatable, read in order)")->required();
  rdf->add_option("--out", job.out, "model file to write (HDF5)")->required();
  rdf->add_option("--seed", seed, "override seed");
  rdf->add_option("--trees", trees, "override forest.trees");
  rdf->add_option("--max-depth", depth, "override forest.max_depth");
  rdf->add_option("--candidate-features", features, "override forest.candidate_features");
  rdf->add_option("--pixels-per-image", pixels, "override pixels.pixels_per_image");
  rdf->add_option("--json", json_path, "also write the training figures as JSON to this file");

  CLI::App* bench = app.add_subcommand("bench", "train our forest and cv::ml::RTrees on the same pixels; report time, accuracy, size, memory, throughput");
  hf::train::RdfBenchmarkSettings b;
  std::string bench_json;
  bench->add_option("--train", b.train_pack, "training pack with part labels")->required();
  bench->add_option("--test", b.test_pack, "held-out pack with part labels")->required();
  bench->add_option("--trees", b.trees, "trees of both forests (default 1)");
  bench->add_option("--max-depth", b.max_depth, "depth of both forests (default 12)");
  bench->add_option("--features", b.features, "candidate features per node = OpenCV feature-matrix columns (default 100)");
  bench->add_option("--pixels-per-image", b.pixels_per_image, "sampled pixels per frame (default 300)");
  bench->add_option("--seed", b.seed, "seed (default 1)");
  bench->add_option("--json", bench_json, "also write the figures as JSON to this file");
  CLI11_PARSE(app, argc, argv);

  try {
    if (rdf->parsed()) {
      job.settings = config.empty() ? hf::forest::RdfSettings{} : hf::forest::load_rdf_settings(config);
      job.config_file = config;
      if (seed) job.settings.seed = *seed;
      if (trees) job.settings.trees = *trees;
      if (depth) job.settings.max_depth = *depth;
      if (features) job.settings.candidate_features = *features;
      if (pixels) job.settings.pixels_per_image = *pixels;
      job.settings.validate(config.empty() ? "command line" : config + " with flags");
      const hf::train::RdfTrainingSummary s = hf::train::run_rdf_training(job);
      fmt::print("{}", s.table());
      fmt::print("wrote {}\n", job.out.string());
      if (!json_path.empty()) hf::write_file_atomically(json_path, s.to_json().dump(2) + "\n");
    } else if (bench->parsed()) {
      const nlohmann::json r = hf::train::run_rdf_benchmark(b);
      fmt::print("{}", hf::train::rdf_benchmark_table(r));
      if (!bench_json.empty()) hf::write_file_atomically(bench_json, r.dump(2) + "\n");
    }
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hf-train: error: {}\n", e.what());
    return 1;
  }
}
