// hf-train hso: HSO's 12 partial-pose forests (Tang et al. ICCV 2015) from dataset packs. Label poses
// in the rig's 26-DoF parametrisation come from a pack's /pose parameters (hf-label synth writes
// them); a pack without them is fitted by the rig's IK to its joints (mapped to the canonical
// skeleton), and the fit's residual is reported. Then the training set (models/hso/
// hso_training_set.hpp), the forests (hso_trainer.hpp) and the model file with its provenance and
// training-data identity (hso_file.hpp).
#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/progress.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/core/setting_limits.hpp"
#include "datasets/pack_list.hpp"
#include "labeling/pose_params.hpp"
#include "models/hand/hand_ik.hpp"
#include "models/hso/hso_file.hpp"
#include "models/hso/hso_trainer.hpp"
#include "train/commands/train_commands.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <fmt/format.h>
#include <memory>
#include <optional>

namespace hf::train {

namespace {
struct HsoFlags {
  std::vector<std::filesystem::path> data;
  std::filesystem::path out;
  std::string json_path;
  hso::HsoSettings s;
  std::optional<std::uint64_t> seed;
};

struct LabelPoses {
  std::vector<std::optional<hand::HandPose>> poses;
  std::size_t from_params = 0, from_ik = 0;
  double ik_mean_residual_mm = 0, ik_max_residual_mm = 0;
};

// The pose of every frame: the pack's parameters when it has them, else the rig's IK fit.
LabelPoses label_poses(const datasets::PackList& data, std::shared_ptr<const hand::HandKinematics> kinematics) {
  LabelPoses out;
  const hand::HandIk ik(kinematics, hand::JointLimits::anatomical());
  std::vector<double> residual;
  for (const auto& pack : data.packs()) {
    const bool has_params = pack->header().pose_param_names == labeling::pose_param_names();
    std::optional<datasets::JointMapping> to_canonical;
    if (!has_params && pack->header().joint_layout != "canonical") to_canonical = datasets::map_between(pack->header().joint_layout, "canonical");
    const std::size_t first = out.poses.size();
    out.poses.resize(first + pack->size());
    std::vector<double> pack_residual(pack->size(), -1);
#pragma omp parallel for schedule(dynamic)
    for (std::size_t i = 0; i < pack->size(); ++i) {
      if (has_params) {
        const std::vector<double> params = pack->pose(i);
        out.poses[first + i] = labeling::pose_from_params(params);
        continue;
      }
      const datasets::Frame f = pack->load(i);
      const datasets::JointPositions joints = to_canonical ? to_canonical->apply(f.joints) : f.joints;
      try {
        const hand::HandIkResult fit = ik.fit(joints);
        out.poses[first + i] = fit.pose;
        pack_residual[i] = fit.mean_residual_mm;
      } catch (const core::Error&) {
        // fewer than three palm joints: the frame is left out and counted as without a pose
      }
    }
    if (has_params) out.from_params += pack->size();
    for (double r : pack_residual)
      if (r >= 0) residual.push_back(r), ++out.from_ik;
  }
  for (double r : residual) out.ik_mean_residual_mm += r / static_cast<double>(residual.size()), out.ik_max_residual_mm = std::max(out.ik_max_residual_mm, r);
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point t) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(); }

void run_hso(HsoFlags& f) {
  std::vector<core::PathFlag> inputs;
  for (const auto& d : f.data) inputs.push_back({"--data", d});
  core::check_outputs_distinct(inputs, {.files = {{"--out", f.out}, {"--json", f.json_path}}});
  if (f.seed) f.s.seed = *f.seed;
  f.s.validate("command line");
  auto t0 = std::chrono::steady_clock::now();
  const datasets::PackList data(f.data);
  auto kinematics = std::make_shared<const hand::HandKinematics>(std::make_shared<const hand::HandRig>(hand::load_default_hand_rig()));
  const LabelPoses labels = label_poses(data, kinematics);
  hso::HsoTrainingSet set;
  {
    core::Progress p("reading frames", data.size());
    set = hso::build_hso_training_set(data, labels.poses, *kinematics, f.s, &p);
  }
  const double read_seconds = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  hso::HsoModel m;
  {
    core::Progress p("growing trees (levels)", static_cast<std::size_t>(hso::kPartialPoseCount) * f.s.trees * (f.s.max_depth + 1));
    m = hso::train_hso_model(set, f.s, &p);
  }
  const double train_seconds = seconds_since(t0);
  nlohmann::json td = data.identity();
  td["content_fingerprint_fnv1a"] = fmt::format("{:016x}", set.content_fingerprint);
  td["frames_kept"] = set.images.size();
  td["frames_without_hand"] = set.frames_without_hand;
  td["frames_without_pose"] = set.frames_without_pose;
  td["poses_from_parameters"] = labels.from_params;
  td["poses_from_ik"] = labels.from_ik;
  if (labels.from_ik) td["ik_mean_residual_mm"] = labels.ik_mean_residual_mm, td["ik_max_residual_mm"] = labels.ik_max_residual_mm;
  m.training_data = td;
  nlohmann::json config = f.s.to_json();
  config["data"] = nlohmann::json::array();
  for (const auto& d : f.data) config["data"].push_back(d.string());
  m.provenance = core::Provenance{"hf-train hso", core::tool_version(), core::git_revision(), f.s.seed, config};
  hso::save_hso_model(f.out, m);

  nlohmann::json summary = {{"training_data", td}, {"read_seconds", read_seconds}, {"train_seconds", train_seconds},
                            {"training_set_bytes", set.memory_bytes()}, {"model_file_bytes", std::filesystem::file_size(f.out)},
                            {"partial_poses", nlohmann::json::array()}};
  fmt::print("hso: {} of {} frames kept ({} without a segmented hand, {} without a pose; poses: {} from parameters, {} from IK",
             set.images.size(), set.frames_read, set.frames_without_hand, set.frames_without_pose, labels.from_params, labels.from_ik);
  if (labels.from_ik) fmt::print(", IK residual mean {:.2f} mm, max {:.2f} mm", labels.ik_mean_residual_mm, labels.ik_max_residual_mm);
  fmt::print(")\ntime: {:.1f} s reading + {:.1f} s growing; model {:.2f} MB\n\n  {:<3} {:<6} {:>5} {:>5} {:>9} {:>8} {:>9} {:>13}\n", read_seconds,
             train_seconds, static_cast<double>(std::filesystem::file_size(f.out)) / 1e6, "p", "layer", "dim_z", "dim_t", "samples",
             "leaves", "clusters", "root tr mm2");
  for (int p = 0; p < hso::kPartialPoseCount; ++p) {
    const hso::PartialPoseForest& pf = m.forests[p];
    const double root_trace = pf.levels.empty() || pf.levels[0].empty() ? 0.0 : pf.levels[0][0].mean_impurity;
    fmt::print("  {:<3} {:<6} {:>5} {:>5} {:>9} {:>8} {:>9} {:>13.1f}\n", p, hso::partial_poses()[p].layer, pf.zeta_dims, pf.theta_dims,
               set.partial[p].size(), pf.leaf_count(), pf.cluster_count(), root_trace);
    summary["partial_poses"].push_back({{"partial_pose", p}, {"layer", hso::partial_poses()[p].layer}, {"samples", set.partial[p].size()},
                                        {"leaves", pf.leaf_count()}, {"clusters", pf.cluster_count()}, {"root_trace_mm2", root_trace}});
  }
  fmt::print("wrote {}\n", f.out.string());
  if (!f.json_path.empty()) core::write_file_atomically(f.json_path, summary.dump(2) + "\n");
}
}  // namespace

void add_hso_command(CLI::App& app) {
  namespace cli = core::cli;
  namespace range = hso::range;
  const auto in = [](hso::IntRange r) { return cli::in_range(r.lo, r.hi); };
  auto f = std::make_shared<HsoFlags>();
  hso::HsoSettings& s = f->s;
  CLI::App* c = app.add_subcommand("hso", "HSO: one forest per partial pose with mixture leaves, silver and golden energies (Tang et al. 2015)");
  c->add_option("--data", f->data, "training dataset pack(s) with joints (and /pose parameters, else IK fits them)")->required();
  c->add_option("--out", f->out, "model file to write (HDF5)")->required();
  c->add_option("--json", f->json_path, "also write the training figures as JSON to this file");
  c->add_option("--seed", f->seed, "seed of the jitter, bagging, candidates and the search's draws")->check(cli::in_range(std::uint64_t{0}, core::kMaxSeed));
  c->add_option("--trees", s.trees, "forest.trees: trees per partial pose (paper: 3)")->check(in(range::kTrees));
  c->add_option("--max-depth", s.max_depth, "forest.max_depth")->check(in(range::kMaxDepth));
  c->add_option("--candidate-features", s.candidate_features, "forest.candidate_features: Eq. 5 features per node")->check(in(range::kCandidateFeatures));
  c->add_option("--min-samples-to-split", s.min_samples_to_split, "forest.min_samples_to_split")->check(in(range::kMinSamplesToSplit));
  c->add_option("--offset-radius-px-m", s.offset_radius_px_m, "feature.offset_radius_px_m: Eq. 5 offsets' disc")->check(cli::in_range(0.0, 10000.0, true));
  c->add_option("--segmentation", s.segmentation, "segmentation.strategy (the hand's pixels, from the depth alone)")
      ->check(CLI::IsMember({"all-valid", "nearest-component", "bottom-edge"}));
  c->add_option("--segment-radius-mm", s.segment_radius_mm, "segmentation.radius_mm")->check(cli::in_range(0.0, 2000.0, true));
  c->add_option("--samples-per-image", s.samples_per_image, "samples.per_image: jittered samples per partial pose and image (paper: 5)")
      ->check(in(range::kSamplesPerImage));
  c->add_option("--jitter-px", s.jitter_px, "samples.jitter_px: p_l's projection moved by +/- this (paper: 5)")->check(cli::in_range(0.0, 50.0));
  c->add_option("--bandwidth-mm", s.bandwidth_mm, "leaves.bandwidth_mm: mean shift of the offsets in a leaf (paper: 10)")->check(cli::in_range(0.0, 1000.0, true));
  c->add_option("--max-clusters", s.max_clusters, "leaves.max_clusters: mixture components per leaf")->check(in(range::kMaxClusters));
  c->add_option("--hypotheses", s.search.hypotheses, "search.hypotheses N (the model's default; hf-predict --hso-hypotheses overrides)")
      ->check(in(range::kHypotheses));
  c->add_option("--samples", s.search.samples, "search.samples M per partial pose (hf-predict --hso-samples overrides)")->check(in(range::kSamples));
  c->callback([f] { run_hso(*f); });
}

}  // namespace hf::train
