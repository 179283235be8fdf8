// hf-train rdf: the per-pixel hand-part random decision forest from dataset packs; under
// `mpirun -np N` the N processes train it together (train/rank_session.hpp), rank 0 prints and
// writes.
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/setting_limits.hpp"
#include "models/forest/hand_parts/rdf_settings.hpp"
#include "train/commands/train_commands.hpp"
#include "train/rank_session.hpp"
#include "train/rdf_training_run.hpp"
#include "train/shipped_configs.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <cstdio>
#include <memory>
#include <optional>

namespace hf::train {

namespace {

struct RdfFlags {
  RdfTrainingJob job;
  std::string config, json_path;
  std::optional<int> trees, depth, features, pixels, scoring;
  std::optional<std::uint64_t> seed;
};

void train(RdfFlags& f, const forest::RankGroup* group) {
  std::vector<core::PathFlag> inputs = {{"--config", f.config}, {"--resume", f.job.resume}};
  for (const auto& d : f.job.data) inputs.push_back({"--data", d});
  core::check_outputs_distinct(inputs, {.files = {{"--out", f.job.out}, {"--json", f.json_path}, {"--checkpoint", f.job.checkpoint}}});
  RdfTrainingJob& job = f.job;
  // Without --config: the shipped train/configs/rdf_default.toml, compiled in (one source of the defaults).
  job.settings = f.config.empty() ? forest::parse_rdf_settings(shipped_rdf_default_toml(), kShippedRdfDefaultName)
                                  : forest::load_rdf_settings(f.config);
  job.config_file = f.config.empty() ? std::string(kShippedRdfDefaultName) : f.config;
  if (f.seed) job.settings.seed = *f.seed;
  if (f.trees) job.settings.trees = *f.trees;
  if (f.depth) job.settings.max_depth = *f.depth;
  if (f.features) job.settings.candidate_features = *f.features;
  if (f.pixels) job.settings.pixels_per_image = *f.pixels;
  if (f.scoring) job.settings.max_scoring_samples = *f.scoring;
  job.settings.validate(f.config.empty() ? std::string(kShippedRdfDefaultName) + " with flags" : f.config + " with flags");
  job.group = group;
  const RdfTrainingSummary s = run_rdf_training(job);
  if (group && group->rank() != 0) return;
  fmt::print("{}", s.table());
  fmt::print("wrote {}\n", job.out.string());
  if (!f.json_path.empty()) core::write_file_atomically(f.json_path, s.to_json().dump(2) + "\n");
}

// Alone, a failure propagates to main (one line, exit 1). In an MPI job a failing rank prints its
// line and ends the whole job, which would otherwise wait for it in the next collective.
void run(RdfFlags& f) {
  const std::unique_ptr<RankSession> session = join_mpi_job();
  if (!session) return train(f, nullptr);
  try {
    train(f, &session->group());
  } catch (const std::exception& e) {
    fmt::print(stderr, "hf-train: error on rank {} of {}: {}\n", session->group().rank(), session->group().size(), e.what());
    std::fflush(stderr);
    session->abort_all(1);
  }
}

}  // namespace

void add_rdf_command(CLI::App& app) {
  namespace cli = core::cli;
  namespace range = forest::rdf_range;
  const auto in = [](forest::RdfIntRange r) { return cli::in_range(r.lo, r.hi); };
  auto f = std::make_shared<RdfFlags>();
  CLI::App* rdf = app.add_subcommand("rdf", "the per-pixel hand-part random decision forest (Keskin et al. 2012)");
  rdf->add_option("--config", f->config, "TOML settings (see train/configs/rdf_default.toml); flags override it");
  rdf->add_option("--data", f->job.data, "training dataset pack(s) with part labels (repeatable, read in order)")->required();
  rdf->add_option("--out", f->job.out, "model file to write (HDF5)")->required();
  rdf->add_option("--seed", f->seed, "override seed")->check(cli::in_range(std::uint64_t{0}, core::kMaxSeed));
  rdf->add_option("--trees", f->trees, "override forest.trees")->check(in(range::kTrees));
  rdf->add_option("--max-depth", f->depth, "override forest.max_depth")->check(in(range::kMaxDepth));
  rdf->add_option("--candidate-features", f->features, "override forest.candidate_features")->check(in(range::kCandidateFeatures));
  rdf->add_option("--pixels-per-image", f->pixels, "override pixels.pixels_per_image")->check(in(range::kPixelsPerImage));
  rdf->add_option("--max-scoring-samples", f->scoring, "override forest.max_scoring_samples (0: score splits on all samples)")
      ->check(in(range::kMaxScoringSamples));
  rdf->add_option("--json", f->json_path, "also write the training figures as JSON to this file");
  rdf->add_option("--checkpoint", f->job.checkpoint, "after each tree, write the forest so far to this resumable checkpoint (HDF5)");
  rdf->add_option("--resume", f->job.resume, "continue from this checkpoint of the same settings and data (to the same model bytes)");
  rdf->add_option("--exit-after-tree", f->job.exit_after_tree,
                  "testing hook: end the process (exit code 3) right after tree K's checkpoint, as a kill would")
      ->check(cli::in_range(0, range::kTrees.hi - 1));
  rdf->callback([f] { run(*f); });
}

}  // namespace hf::train
