#include "eval/fingertip_commands.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/progress.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/cvar_loader.hpp"
#include "eval/fingertip_evaluation.hpp"
#include "eval/fingertip_visibility.hpp"
#include "eval/tip_annotation_stats.hpp"
#include "models/fingertip/hand_model_estimator.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <memory>

namespace hf::eval {

namespace fs = std::filesystem;
using namespace hf::fingertip;

namespace {

struct Common {
  std::string config_path, model_path, cvar_root = std::string(HANDFORGE_DEFAULT_CVAR_ROOT), json_path;
  std::vector<std::string> folders;
  std::uint64_t seed = 1;  // recorded in the provenance; the evaluation draws nothing
};

EstimatorSettings load_settings(const Common& c) {
  return c.config_path.empty() ? EstimatorSettings{} : EstimatorSettings::from_toml_file(c.config_path);
}

HandModelEstimator make_estimator(const Common& c) {
  std::optional<BlobClassifier> clf;
  if (!c.model_path.empty()) clf = BlobClassifier::load(c.model_path);
  return HandModelEstimator(load_settings(c), std::move(clf));
}

nlohmann::json effective_config(const Common& c, const HandModelEstimator& e) {
  return {{"settings", e.settings().to_json()}, {"model", c.model_path}, {"cvar_root", c.cvar_root},
          {"folders", c.folders}, {"config_file", c.config_path}};
}

datasets::CvarDataset open_cvar(const Common& c, const std::vector<std::string>& folders) {
  datasets::CvarOptions o;
  o.folders = folders;
  return datasets::CvarDataset(c.cvar_root, o);
}

FingertipVisibility read_visibility(const Common& c, const datasets::CvarDataset& data) {
  FingertipVisibility vis;
  for (const std::string& f : data.folders()) {
    const fs::path p = fs::path(c.cvar_root) / f / "visible_fingertips.txt";
    if (!fs::exists(p)) throw core::Error(fmt::format("{}: no such file (needed for the fingertip evaluation)", p.string()));
    read_fingertip_visibility(p, vis);
  }
  return vis;
}

void run_eval(const Common& c, const std::string& predictions_path) {
  const HandModelEstimator est = make_estimator(c);
  const datasets::CvarDataset data = open_cvar(c, c.folders);
  const FingertipVisibility vis = read_visibility(c, data);
  core::Progress progress("fingertips eval", data.size());
  const auto result = evaluate_fingertips(
      data, datasets::benchmark_joints("cvar").fingertips,
      [&](std::size_t i, const datasets::Frame&) { return vis.find(data.image_path(i).string()); }, est,
      !predictions_path.empty(), [&] { progress.tick(); });
  progress.finish();
  fmt::print("fingertip accuracy: visible tips within 15 mm, Hungarian one-to-one matching of unordered detections\n");
  fmt::print("classifier: {}\n", est.has_classifier() ? c.model_path : "none (every blob in the area window)");
  fmt::print("{:<7} {:>7} {:>9} {:>8} {:>8} {:>9} {:>9} {:>8} {:>10} {:>8} {:>8} {:>8}  {}\n", "folder", "frames", "hand",
             "visible", "correct", "accuracy", "image-pl", "paper", "precision", "no hand", "ceiling", "surface", "role");
  auto row = [&](const FolderFingertipAccuracy& a) {
    const auto paper = paper_fingertip_accuracy(a.folder);
    const char* role = a.folder == "P1" || a.folder == "P3" ? "tuning" : (a.folder == "all" ? "" : "held out");
    fmt::print("{:<7} {:>7} {:>8.1f}% {:>8} {:>8} {:>8.1f}% {:>8.1f}% {:>8} {:>9.1f}% {:>8} {:>7.1f}% {:>7.1f}%  {}\n", a.folder,
               a.frames, a.frames ? 100.0 * a.frames_with_hand / a.frames : 0.0, a.visible_tips, a.correct_tips,
               100 * a.accuracy(), 100 * a.image_plane_accuracy(),
               paper ? fmt::format("{:.1f}%", 100 * *paper) : std::string("-"), 100 * a.precision(), a.frames_no_hand,
               100 * a.depth_agreement(), 100 * a.surface_agreement(), role);
  };
  for (const auto& a : result.folders) row(a);
  row(result.total);
  fmt::print("image-pl: the same accuracy with the distance read in the image plane (the detection's viewing ray at "
             "the annotated depth); no hand: frames where no blob passed the classifier and the cues\n");
  fmt::print("\nper-finger detection recall (3D, 15 mm) and the blobs against the annotation (hand: the mean "
             "annotated joint inside the outline):\n");
  fmt::print("{:<7} {:>7} {:>7} {:>7} {:>7} {:>7}   {:>6} {:>9} {:>9} {:>9} {:>9} {:>12} {:>7}\n", "folder", "thumb", "index",
             "middle", "ring", "pinky", "hand", "non-hand", "clf prec", "clf rec", "hand kept", "hand chosen", "planes");
  auto blob_row = [&](const FolderFingertipAccuracy& a) {
    fmt::print("{:<7}", a.folder);
    for (int t = 0; t < 5; ++t)
      fmt::print(" {:>6.1f}%", a.visible_per_finger[t] ? 100.0 * a.correct_per_finger[t] / a.visible_per_finger[t] : 0.0);
    fmt::print("   {:>6} {:>9} {:>8.1f}% {:>8.1f}% {:>9} {:>6}/{:<5} {:>7}\n", a.hand_blobs, a.non_hand_blobs,
               100 * a.classifier_precision(), 100 * a.classifier_recall(), a.hand_blobs_passed, a.frames_hand_blob_chosen,
               a.frames_with_hand_blob, a.frames_with_plane);
  };
  for (const auto& a : result.folders) blob_row(a);
  blob_row(result.total);
  fmt::print("\ndepth error of the detection on each visible tip's viewing ray (detection z - annotated z, mm):\n");
  fmt::print("{:<7} {:>6} {:>7} {:>7} {:>7} {:>7} {:>7}\n", "folder", "tips", "p10", "p25", "median", "p75", "p90");
  for (const auto& a : result.folders) {
    const Distribution d = Distribution::of(a.on_ray_depth_error_mm);
    fmt::print("{:<7} {:>6} {:>7.1f} {:>7.1f} {:>7.1f} {:>7.1f} {:>7.1f}\n", a.folder, d.count, d.p10, d.p25, d.p50, d.p75, d.p90);
  }
  fmt::print("ceiling: visible tips whose annotated pixel, back-projected with the surface depth read as the estimator "
             "reads it (median within {} px) plus the finger radius {} mm along the ray, lies within 15 mm of the "
             "annotated 3D tip; surface: the same without the radius\n",
             est.settings().fingertips.tip_depth_disc_px, est.settings().fingertips.finger_radius_mm);
  fmt::print("\nmissed visible fingertips by the stage that lost them:\n");
  for (const auto& a : result.folders) {
    fmt::print("  {}:", a.folder);
    for (const auto& [stage, n] : a.missed_by_stage) fmt::print(" {} {},", stage, n);
    fmt::print("\n");
    if (!a.rejected_by_test.empty()) {
      fmt::print("     candidate rejected by:");
      for (const auto& [test, n] : a.rejected_by_test) fmt::print(" {} {},", test, n);
      fmt::print("\n");
    }
  }
  const core::Provenance prov{"hf-eval fingertips", core::tool_version(), core::git_revision(), c.seed, effective_config(c, est)};
  if (!c.json_path.empty()) {
    nlohmann::json j{{"provenance", prov.to_json()},
                     {"metric", "fraction of visible fingertips with a detected fingertip within 15 mm (3D)"},
                     {"matching", "Hungarian one-to-one assignment: most correct tips, then least total distance"},
                     {"tuning_folders", {"P1", "P3"}},
                     {"paper_reference", "Table 1 of Real-Time Hand Model Estimation from Depth Images for Wearable AR Glasses"}};
    for (const auto& a : result.folders) j["folders"].push_back(a.to_json());
    j["all_folders"] = result.total.to_json();
    core::write_file_atomically(c.json_path, j.dump(2) + "\n");
  }
  if (!predictions_path.empty()) {
    nlohmann::json j{{"provenance", prov.to_json()}, {"keypoint_names", HandModel::keypoint_names()}};
    j["frames"] = nlohmann::json::array();
    for (const auto& f : result.frames) {
      nlohmann::json fj = f.model.to_json();
      fj["frame_id"] = f.frame_id;
      fj["visible_fingertips"] = f.visible;
      fj["correct_fingertips"] = f.correct;
      j["frames"].push_back(fj);
    }
    core::write_file_atomically(predictions_path, j.dump(1) + "\n");
  }
}

void run_tip_stats(const Common& c, const TipAnnotationSettings& ts) {
  const HandModelEstimator est = make_estimator(c);
  const datasets::CvarDataset data = open_cvar(c, c.folders);
  const FingertipVisibility vis = read_visibility(c, data);
  const datasets::BenchmarkJoints& joints = datasets::benchmark_joints("cvar");
  std::vector<int> dips;
  for (int t : joints.fingertips) dips.push_back(data.layout().parent(t));
  std::vector<TipAnnotationSample> samples;
  core::Progress progress("fingertips tip-stats", data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    const datasets::Frame f = data.load(i);
    if (const FingertipFlags* flags = vis.find(data.image_path(i).string())) {
      FingertipFlags visible = *flags;
      for (int t = 0; t < 5; ++t)
        if (!f.joints.valid[joints.fingertips[t]]) visible[t] = 0;
      for (auto& k : measure_tip_annotations(f, joints.fingertips, dips, visible, est, ts)) samples.push_back(k);
    }
    progress.tick();
  }
  progress.finish();
  const auto summaries = summarise_tip_annotations(samples);
  fmt::print("annotated tip vs depth image, visible tips (percentiles p10 / p25 / median / p75 / p90)\n");
  fmt::print("{:<8} {:>6}  {:<42} {:<42} {:>10}\n", "group", "tips", "annotated z - surface depth (mm)",
             "annotated pixel to finger end (mm)", "depth edge");
  auto cells = [](const Distribution& d) {
    return fmt::format("{:6.1f} {:6.1f} {:6.1f} {:6.1f} {:6.1f} n={}", d.p10, d.p25, d.p50, d.p75, d.p90, d.count);
  };
  for (const auto& s : summaries)
    fmt::print("{:<8} {:>6}  {:<42} {:<42} {:>10}\n", s.group, s.tips, cells(s.depth_behind_surface_mm), cells(s.inset_mm),
               s.ends_at_depth_edge);
  if (!c.json_path.empty()) {
    nlohmann::json cfg = effective_config(c, est);
    cfg["depth_edge_mm"] = ts.depth_edge_mm;
    cfg["max_walk_mm"] = ts.max_walk_mm;
    cfg["surface_radius_px"] = ts.surface_radius_px;
    nlohmann::json j{{"provenance", core::Provenance{"hf-eval tip-stats", core::tool_version(), core::git_revision(), c.seed, cfg}.to_json()},
                     {"groups", nlohmann::json::array()}};
    for (const auto& s : summaries) j["groups"].push_back(s.to_json());
    core::write_file_atomically(c.json_path, j.dump(2) + "\n");
  }
}

void add_common(CLI::App* sub, Common& c) {
  sub->add_option("--config", c.config_path, "estimator settings TOML ([planes], [blobs], [classifier], [wrist], [fingertips], [tracker])");
  sub->add_option("--model", c.model_path, "blob classifier model file (hf-train svm); without it no blob is rejected");
  sub->add_option("--json", c.json_path, "also write the figures as JSON to this file");
  sub->add_option("--root", c.cvar_root, "CVAR root holding P1, P3, ...");
  sub->add_option("--folders", c.folders, "CVAR folders (default: all present)")->delimiter(',');
}

}  // namespace

struct FingertipCommands::Options {
  Common common;
  std::string predictions;
  TipAnnotationSettings tip_stats;
};

FingertipCommands::FingertipCommands(CLI::App& app) : options_(std::make_unique<Options>()) {
  Options& o = *options_;
  fingertips_ = app.add_subcommand("fingertips", "AR-glasses estimator: per-folder CVAR fingertip accuracy beside the paper's Table 1, stage losses");
  add_common(fingertips_, o.common);
  fingertips_->add_option("--predictions", o.predictions, "also write every frame's hand model (8 keypoints) as JSON");
  tip_stats_ = app.add_subcommand("tip-stats", "AR-glasses estimator: where the annotated CVAR tips sit relative to the depth image");
  add_common(tip_stats_, o.common);
  tip_stats_->add_option("--depth-edge-mm", o.tip_stats.depth_edge_mm, "depth step that ends a finger seen against the palm")
      ->check(core::cli::in_range(0.0, 1000.0, true));
  tip_stats_->add_option("--max-walk-mm", o.tip_stats.max_walk_mm, "longest walk to the finger's end")
      ->check(core::cli::in_range(0.0, 1000.0, true));
}

FingertipCommands::~FingertipCommands() = default;

bool FingertipCommands::run() const {
  const Common& c = options_->common;
  const std::vector<core::PathFlag> inputs = {{"--config", c.config_path}, {"--model", c.model_path}, {"--root", c.cvar_root}};
  if (fingertips_->parsed())
    core::check_outputs_distinct(inputs, {.files = {{"--json", c.json_path}, {"--predictions", options_->predictions}}});
  if (tip_stats_->parsed()) core::check_outputs_distinct(inputs, {.files = {{"--json", c.json_path}}});
  if (fingertips_->parsed()) return run_eval(options_->common, options_->predictions), true;
  if (tip_stats_->parsed()) return run_tip_stats(options_->common, options_->tip_stats), true;
  return false;
}

}  // namespace hf::eval
