// hf-train retrieval: the large and small databases of the hierarchical nearest-neighbour search
// (the NCTU thesis, §4, on depth), rendered over poses of `hf-label synth`'s sampler and written as one
// model file of kind retrieval-db (models/retrieval/retrieval_file.hpp).
#include "datasets/camera.hpp"
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/setting_limits.hpp"
#include "labeling/synth_config.hpp"
#include "models/retrieval/retrieval_file.hpp"
#include "train/commands/train_commands.hpp"
#include "train/retrieval_database_build.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <optional>

namespace hf::train {

namespace {

struct RetrievalFlags {
  RetrievalBuildSettings build;
  std::filesystem::path synth_config, out, json_path;
  std::optional<std::string> camera;
  std::optional<std::uint64_t> seed;
  std::string segmentation = "all-valid";
};

void run(RetrievalFlags& f) {
  std::vector<core::PathFlag> inputs;
  if (!f.synth_config.empty()) inputs.push_back({"--synth-config", f.synth_config});
  for (const auto& p : f.build.real_packs) inputs.push_back({"--real-pack", p});
  core::check_outputs_distinct(inputs, {.files = {{"--out", f.out}, {"--json", f.json_path}}});
  const auto t0 = std::chrono::steady_clock::now();
  if (!f.synth_config.empty()) f.build.synth = labeling::load_synth_config(f.synth_config);
  if (f.camera) f.build.synth.camera = *f.camera;
  if (f.seed) f.build.synth.seed = *f.seed;
  f.build.segmentation.strategy = segmentation::hand_region_strategy(f.segmentation);
  RetrievalBuildSummary s;
  const retrieval::RetrievalDatabase db = build_retrieval_database(f.build, "hf-train retrieval", &s);
  retrieval::save_retrieval_database(f.out, db);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto bytes = std::filesystem::file_size(f.out);
  fmt::print("retrieval database: {} of {} rendered entries kept, {} small entries (farthest-point sampling)\n", s.kept, s.rendered, s.small);
  if (!f.build.real_packs.empty())
    fmt::print("  {} of {} real frames added to both databases ({:.1f} s): {} entries, {} small\n", s.real_kept, s.real_frames, s.real_seconds,
               db.size(), db.small_size());
  fmt::print("  image PCA {} of {} dims, pose PCA {} of {} dims\n", db.image_pca.dimension(), retrieval::kTinyPixels,
             db.pose_pca.dimension(), 3 * db.joint_count);
  fmt::print("  render {:.1f} s, select {:.1f} s, PCA {:.1f} s, total {:.1f} s; {:.1f} MB on disk ({:.0f} bytes per entry)\n",
             s.render_seconds, s.select_seconds, s.pca_seconds, seconds, bytes / 1e6, static_cast<double>(bytes) / s.kept);
  fmt::print("wrote {}\n", f.out.string());
  if (!f.json_path.empty()) {
    nlohmann::json j = s.to_json();
    j["total_seconds"] = seconds, j["bytes"] = bytes, j["settings"] = f.build.to_json();
    core::write_file_atomically(f.json_path, j.dump(2) + "\n");
  }
}

}  // namespace

void add_retrieval_command(CLI::App& app) {
  namespace cli = core::cli;
  auto f = std::make_shared<RetrievalFlags>();
  CLI::App* c = app.add_subcommand("retrieval", "the databases of hierarchical nearest-neighbour pose retrieval (NCTU thesis §4, on depth)");
  c->add_option("--synth-config", f->synth_config, "hf-label synth's TOML: the camera and pose sampler of the rendered entries")
      ->check(CLI::ExistingFile);
  c->add_option("--camera", f->camera, "render camera preset (default: the config's, else icvl)")
      ->check(CLI::IsMember(datasets::camera_preset_names()));
  c->add_option("--seed", f->seed, "seed of the rendered poses (default: the config's)")->check(cli::in_range(std::uint64_t{0}, core::kMaxSeed));
  c->add_option("--entries", f->build.entries, "poses rendered into the large database")
      ->check(cli::in_range(std::size_t{2}, std::size_t{10'000'000}));
  c->add_option("--small", f->build.small_entries, "entries of the small database (farthest-point sampling; at most --entries)")
      ->check(cli::in_range(std::size_t{2}, std::size_t{10'000'000}));
  c->add_option("--image-dims", f->build.image_dimension, "image PCA components, the kd-tree's dimension")->check(cli::in_range(1, 256));
  c->add_option("--pose-dims", f->build.pose_dimension, "pose PCA components (clustering, large-database sampling)")->check(cli::in_range(1, 63));
  c->add_option("--pca-rows", f->build.pca_rows, "rows each PCA is fitted on (evenly spaced)")
      ->check(cli::in_range(std::size_t{2}, std::size_t{20000}));
  c->add_option("--box-mm", f->build.tiny.box_mm, "side of the metric box the hand is cropped to")->check(cli::in_range(50.0, 1000.0));
  c->add_option("--edge-step-mm", f->build.tiny.edge_step_mm, "a depth step larger than this is an edge")->check(cli::in_range(0.0, 500.0, true));
  c->add_option("--segmentation", f->segmentation, "how a query's hand is found (recorded in the file)")
      ->check(CLI::IsMember({"all-valid", "nearest-component", "bottom-edge"}));
  c->add_option("--segment-radius-mm", f->build.segmentation.radius_mm, "the segmentation's radius")->check(cli::in_range(10.0, 2000.0));
  c->add_option("--real-pack", f->build.real_packs,
                "pack(s) of real frames with joints and an IK-fitted /pose (hf-label relabel), added to the small database")
      ->check(CLI::ExistingFile);
  c->add_option("--out", f->out, "model file to write (HDF5, kind retrieval-db)")->required();
  c->add_option("--json", f->json_path, "also write the build's figures as JSON to this file");
  c->callback([f] { run(*f); });
}

}  // namespace hf::train
