// hf-train: grow a model. Subcommands: rdf (the per-pixel hand-part forest, from dataset packs),
// svm (the AR-glasses blob classifier, from CVAR folders and synthetic scenes), bench (our forest
// against OpenCV's RTrees on the same pixels).
#include "datasets/core/atomic_write.hpp"

#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/setting_limits.hpp"
#include "datasets/core/tool_init.hpp"
#include "models/forest/hand_parts/rdf_settings.hpp"
#include "train/bench/rdf_bench.hpp"
#include "train/rdf_training_run.hpp"
#include "train/svm_training.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <optional>

int main(int argc, char** argv) {
  hf::core::init_tool();
  CLI::App app{"hf-train: grow a model, one subcommand per model family (rdf from dataset packs of hf-label synth or "
               "hf-data convert; svm from CVAR folders and synthetic scenes); bench compares our forest with RTrees"};
  app.require_subcommand(1);
  app.failure_message(hf::core::cli::one_line_failure);
  namespace cli = hf::core::cli;
  namespace range = hf::forest::rdf_range;
  const auto in = [](hf::forest::RdfIntRange r) { return cli::in_range(r.lo, r.hi); };
  const CLI::Validator seed_range = cli::in_range(std::uint64_t{0}, hf::core::kMaxSeed);

  CLI::App* rdf = app.add_subcommand("rdf", "the per-pixel hand-part random decision forest (Keskin et al. 2012)");
  hf::train::RdfTrainingJob job;
  std::string config, json_path;
  std::optional<int> trees, depth, features, pixels, scoring;
  std::optional<std::uint64_t> seed;
  rdf->add_option("--config", config, "TOML settings (see train/configs/rdf_default.toml); flags override it");
  rdf->add_option("--data", job.data, "training dataset pack(s) with part labels (repeatable, read in order)")->required();
  rdf->add_option("--out", job.out, "model file to write (HDF5)")->required();
  rdf->add_option("--seed", seed, "override seed")->check(seed_range);
  rdf->add_option("--trees", trees, "override forest.trees")->check(in(range::kTrees));
  rdf->add_option("--max-depth", depth, "override forest.max_depth")->check(in(range::kMaxDepth));
  rdf->add_option("--candidate-features", features, "override forest.candidate_features")->check(in(range::kCandidateFeatures));
  rdf->add_option("--pixels-per-image", pixels, "override pixels.pixels_per_image")->check(in(range::kPixelsPerImage));
  rdf->add_option("--max-scoring-samples", scoring, "override forest.max_scoring_samples (0: score splits on all samples)")
      ->check(in(range::kMaxScoringSamples));
  rdf->add_option("--json", json_path, "also write the training figures as JSON to this file");

  CLI::App* bench = app.add_subcommand("bench", "train our forest and cv::ml::RTrees on the same pixels; report time, accuracy, size, memory, throughput");
  hf::train::RdfBenchmarkSettings b;
  std::string bench_json;
  bench->add_option("--train", b.train_pack, "training pack with part labels")->required();
  bench->add_option("--test", b.test_pack, "held-out pack with part labels")->required();
  bench->add_option("--trees", b.trees, "trees of both forests (default 1)")->check(in(range::kTrees));
  bench->add_option("--max-depth", b.max_depth, "depth of both forests (default 12)")->check(in(range::kMaxDepth));
  bench->add_option("--features", b.features, "candidate features per node = OpenCV feature-matrix columns (default 100)")
      ->check(in(range::kCandidateFeatures));
  bench->add_option("--pixels-per-image", b.pixels_per_image, "sampled pixels per frame (default 300)")->check(in(range::kPixelsPerImage));
  bench->add_option("--max-scoring-samples", b.max_scoring_samples,
                    "ours: nodes score splits on at most this many random samples, 0 = all (default 10000)")
      ->check(in(range::kMaxScoringSamples));
  bench->add_option("--seed", b.seed, "seed (default 1)")->check(seed_range);
  bench->add_option("--json", bench_json, "also write the figures as JSON to this file");
  CLI::App* svm = app.add_subcommand("svm", "the AR-glasses false-positive rejection SVR (EPS_SVR, RBF) on 48 contour distances");
  hf::train::SvmTrainingJob svm_job;
  std::string svm_settings, svm_json, svm_cvar;
  svm->add_option("--cvar", svm_cvar, "CVAR root holding P1, P3, ... (annotated hand blobs)");
  svm->add_option("--folders", svm_job.folders, "CVAR folders to train on (tune on P1 P3; P4 P5 are held out)");
  svm->add_option("--settings", svm_settings, "estimator settings TOML ([planes], [blobs], [classifier], ...)");
  svm->add_option("--synthetic-hands", svm_job.synthetic_hands, "synthetic hand scenes (positives, default 300)")
      ->check(cli::in_range(std::size_t{0}, hf::core::kMaxFrames));
  svm->add_option("--synthetic-distractors", svm_job.synthetic_distractors, "synthetic non-hand scenes (negatives, default 300)")
      ->check(cli::in_range(std::size_t{0}, hf::core::kMaxFrames));
  // The SVR's own domain: C and gamma positive, the tube no wider than the 0..1 targets.
  svm->add_option("--svr-c", svm_job.svr.c, "SVR cost C")->check(cli::in_range(0.0, 1e6, true));
  svm->add_option("--svr-gamma", svm_job.svr.gamma, "RBF gamma (features in decimetres)")->check(cli::in_range(0.0, 1e6, true));
  svm->add_option("--svr-epsilon", svm_job.svr.epsilon, "SVR epsilon")->check(cli::in_range(0.0, 1.0));
  svm->add_option("--seed", svm_job.seed, "seed of the synthetic scenes (default 1)")->check(seed_range);
  svm->add_option("--out", svm_job.out, "model file to write (HDF5)")->required();
  svm->add_option("--json", svm_json, "also write the figures as JSON to this file");
  CLI11_PARSE(app, argc, argv);

  try {
    if (rdf->parsed()) {
      std::vector<hf::core::PathFlag> inputs = {{"--config", config}};
      for (const auto& d : job.data) inputs.push_back({"--data", d});
      hf::core::check_outputs_distinct(inputs, {.files = {{"--out", job.out}, {"--json", json_path}}});
      job.settings = config.empty() ? hf::forest::RdfSettings{} : hf::forest::load_rdf_settings(config);
      job.config_file = config;
      if (seed) job.settings.seed = *seed;
      if (trees) job.settings.trees = *trees;
      if (depth) job.settings.max_depth = *depth;
      if (features) job.settings.candidate_features = *features;
      if (pixels) job.settings.pixels_per_image = *pixels;
      if (scoring) job.settings.max_scoring_samples = *scoring;
      job.settings.validate(config.empty() ? "command line" : config + " with flags");
      const hf::train::RdfTrainingSummary s = hf::train::run_rdf_training(job);
      fmt::print("{}", s.table());
      fmt::print("wrote {}\n", job.out.string());
      if (!json_path.empty()) hf::core::write_file_atomically(json_path, s.to_json().dump(2) + "\n");
    } else if (svm->parsed()) {
      hf::core::check_outputs_distinct({{"--cvar", svm_cvar}, {"--settings", svm_settings}},
                                       {.files = {{"--out", svm_job.out}, {"--json", svm_json}}});
      if (!svm_job.folders.empty() && svm_cvar.empty()) throw hf::core::Error("--folders needs --cvar");
      svm_job.cvar_root = svm_cvar;
      if (!svm_settings.empty()) svm_job.settings = hf::fingertip::EstimatorSettings::from_toml_file(svm_settings);
      svm_job.extra_config = {{"settings_file", svm_settings}};
      const hf::train::SvmTrainingSummary s = hf::train::run_svm_training(svm_job);
      fmt::print("{}wrote {}\n", s.table(), svm_job.out.string());
      if (!svm_json.empty()) hf::core::write_file_atomically(svm_json, s.to_json().dump(2) + "\n");
    } else if (bench->parsed()) {
      hf::core::check_outputs_distinct({{"--train", b.train_pack}, {"--test", b.test_pack}}, {.files = {{"--json", bench_json}}});
      const nlohmann::json r = hf::train::run_rdf_benchmark(b);
      fmt::print("{}", hf::train::rdf_benchmark_table(r));
      if (!bench_json.empty()) hf::core::write_file_atomically(bench_json, r.dump(2) + "\n");
    }
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hf-train: error: {}\n", e.what());
    return 1;
  }
}
