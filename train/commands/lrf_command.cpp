// hf-train lrf: the Latent Regression Forest (Tang et al. CVPR 2014, §4.2) from dataset packs and a latent
// tree model (hf-train ltm): read the packs and segment every frame, grow the staged forest with its
// error regressor (Algorithm 1), write the model file (kind "lrf", the LTM embedded) and report.
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/progress.hpp"
#include "datasets/core/setting_limits.hpp"
#include "datasets/pack_list.hpp"
#include "models/latent_tree/latent_tree_file.hpp"
#include "models/lrf/lrf_file.hpp"
#include "models/lrf/lrf_trainer.hpp"
#include "train/commands/train_commands.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>

namespace hf::train {

namespace {

struct LrfFlags {
  std::vector<std::filesystem::path> data;
  std::filesystem::path ltm, out;
  std::string config, json_path;
  std::optional<int> trees, depth, features, subsets, error_layers, jitter_copies;
  std::optional<double> division_gain_mm2, bandwidth_mm;
  std::optional<bool> error_regressor;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> segmentation;
};

// FNV-1a of a file's bytes: the LTM by content.
std::string file_fingerprint(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw core::Error(fmt::format("{}: cannot read", p.string()));
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) h = (h ^ static_cast<unsigned char>(*it)) * 0x100000001b3ull;
  return fmt::format("{:016x}", h);
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

lrf::LrfSettings effective_settings(const LrfFlags& f) {
  lrf::LrfSettings s = f.config.empty() ? lrf::LrfSettings{} : lrf::load_lrf_settings(f.config);
  if (f.seed) s.seed = *f.seed;
  if (f.trees) s.trees = *f.trees;
  if (f.depth) s.max_depth = *f.depth;
  if (f.features) s.candidate_features = *f.features;
  if (f.division_gain_mm2) s.division_gain_mm2 = *f.division_gain_mm2;
  if (f.subsets) s.subsets = *f.subsets;
  if (f.error_regressor) s.error_regressor = *f.error_regressor;
  if (f.error_layers) s.error_layers = *f.error_layers;
  if (f.jitter_copies) s.jitter_copies = *f.jitter_copies;
  if (f.bandwidth_mm) s.bandwidth_mm = *f.bandwidth_mm;
  if (f.segmentation) s.segmentation = *f.segmentation;
  s.validate(f.config.empty() ? "command line" : f.config + " with flags");
  return s;
}

void run(const LrfFlags& f) {
  std::vector<core::PathFlag> inputs = {{"--config", f.config}, {"--ltm", f.ltm}};
  for (const auto& d : f.data) inputs.push_back({"--data", d});
  core::check_outputs_distinct(inputs, {.files = {{"--out", f.out}, {"--json", f.json_path}}});
  const lrf::LrfSettings settings = effective_settings(f);
  const latent_tree::LatentTreeFile ltm = latent_tree::load_latent_tree(f.ltm);
  const int subsets = lrf::subset_count(ltm.tree, settings);

  auto t0 = std::chrono::steady_clock::now();
  const datasets::PackList data(f.data);
  lrf::LrfTrainingSet set;
  {
    core::Progress p("reading frames", data.size());
    set = lrf::build_lrf_training_set(data, settings, ltm.joint_layout, subsets, &p);
  }
  const double load_seconds = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  lrf::LrfTrainingReport report;
  lrf::LrfForest forest = lrf::train_lrf(set, ltm.tree, settings, &report);
  const double train_seconds = seconds_since(t0);
  forest.ltm_distance = std::string(latent_tree::distance_name(ltm.distance));
  forest.ltm_fingerprint = file_fingerprint(f.ltm);
  nlohmann::json td = data.identity();
  td["content_fingerprint_fnv1a"] = fmt::format("{:016x}", set.content_fingerprint);
  td["frames_kept"] = set.frames.size();
  td["frames_without_hand"] = set.frames_without_hand;
  td["frames_with_invalid_joints"] = set.frames_with_invalid_joints;
  td["ltm"] = {{"path", f.ltm.string()}, {"fingerprint_fnv1a", forest.ltm_fingerprint}, {"distance", forest.ltm_distance}};
  forest.training_data = td;
  nlohmann::json config = settings.to_json();
  config["data"] = nlohmann::json::array();
  for (const auto& d : f.data) config["data"].push_back(d.string());
  config["ltm"] = f.ltm.string();
  config["config_file"] = f.config;
  forest.provenance = core::Provenance{"hf-train lrf", core::tool_version(), core::git_revision(), settings.seed, config};
  lrf::save_lrf(f.out, forest);

  const auto stages = forest.stage_vertices().size();
  fmt::print("lrf: {} of {} frames kept ({} without a segmented hand, {} with an invalid joint), joint set {}, LTM {} ({} stages), "
             "D = {} subsets\n",
             set.frames.size(), set.frames_read, set.frames_without_hand, set.frames_with_invalid_joints, set.joint_layout,
             forest.ltm_distance, stages, subsets);
  fmt::print("{} trees: {} split nodes ({} of them the error regressor's), {} division nodes; {} stage samples, {} validation samples\n",
             settings.trees, report.split_nodes, report.error_split_nodes, report.division_nodes, report.stage_samples,
             report.validation_samples);
  fmt::print("time: {:.1f} s reading + {:.1f} s growing; model {:.2f} MB on disk\n", load_seconds, train_seconds,
             static_cast<double>(std::filesystem::file_size(f.out)) / 1e6);
  fmt::print("wrote {}\n", f.out.string());
  if (!f.json_path.empty()) {
    nlohmann::json j = {{"kind", lrf::kLrfKind}, {"frames_read", set.frames_read}, {"frames_kept", set.frames.size()},
                        {"frames_without_hand", set.frames_without_hand}, {"frames_with_invalid_joints", set.frames_with_invalid_joints},
                        {"joint_layout", set.joint_layout}, {"ltm_distance", forest.ltm_distance}, {"stages", stages},
                        {"subsets", subsets}, {"split_nodes", report.split_nodes}, {"error_split_nodes", report.error_split_nodes},
                        {"division_nodes", report.division_nodes}, {"stage_samples", report.stage_samples},
                        {"validation_samples", report.validation_samples}, {"read_seconds", load_seconds},
                        {"train_seconds", train_seconds}, {"model_file_bytes", std::filesystem::file_size(f.out)}};
    core::write_file_atomically(f.json_path, j.dump(2) + "\n");
  }
}

}  // namespace

void add_lrf_command(CLI::App& app) {
  namespace cli = core::cli;
  namespace range = lrf::range;
  const auto in = [](lrf::IntRange r) { return cli::in_range(r.lo, r.hi); };
  auto f = std::make_shared<LrfFlags>();
  CLI::App* c = app.add_subcommand("lrf", "the Latent Regression Forest: coarse-to-fine search along a latent tree model (Tang et al. 2014, §4.2)");
  c->add_option("--config", f->config, "TOML settings (train/configs/lrf_default.toml); flags override it");
  c->add_option("--data", f->data, "training dataset pack(s) with joints (repeatable, read in order)")->required();
  c->add_option("--ltm", f->ltm, "the latent tree model (hf-train ltm, kind latent-tree); its joint set is the forest's")->required();
  c->add_option("--out", f->out, "model file to write (HDF5, kind lrf)")->required();
  c->add_option("--json", f->json_path, "also write the training figures as JSON to this file");
  c->add_option("--seed", f->seed, "override seed")->check(cli::in_range(std::uint64_t{0}, core::kMaxSeed));
  c->add_option("--trees", f->trees, "override forest.trees")->check(in(range::kTrees));
  c->add_option("--max-depth", f->depth, "override forest.max_depth (split depth of one stage)")->check(in(range::kMaxDepth));
  c->add_option("--candidate-features", f->features, "override forest.candidate_features")->check(in(range::kCandidateFeatures));
  c->add_option("--division-gain-mm2", f->division_gain_mm2, "override forest.division_gain_mm2 (below it a node divides)")
      ->check(cli::in_range(0.0, lrf::kMaxDivisionGainMm2));
  c->add_option("--subsets", f->subsets, "override staging.subsets (D of Algorithm 1; 0: the LTM's levels + 1)")
      ->check(in(range::kSubsets));
  c->add_option("--error-regressor", f->error_regressor, "override staging.error_regressor (true or false)");
  c->add_option("--error-layers", f->error_layers, "override staging.error_layers")->check(in(range::kErrorLayers));
  c->add_option("--jitter-copies", f->jitter_copies, "override samples.jitter_copies")->check(in(range::kJitterCopies));
  c->add_option("--bandwidth-mm", f->bandwidth_mm, "override inference.bandwidth_mm (mean shift of the trees' votes)")
      ->check(cli::in_range(0.0, lrf::kMaxBandwidthMm, true));
  c->add_option("--segmentation", f->segmentation, "override segmentation.strategy (how rho0's pixels are found)")
      ->check(CLI::IsMember({"all-valid", "nearest-component", "bottom-edge"}));
  c->callback([f] { run(*f); });
}

}  // namespace hf::train
