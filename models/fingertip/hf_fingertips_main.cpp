// hf-fingertips: the AR-glasses hand model estimator on CVAR folders and synthetic scenes.
//   eval       per-folder fingertip accuracy (visible tips within 15 mm, Hungarian one-to-one
//              matching) beside the paper's Table 1, with the per-stage analysis of missed tips
//   predict    the 8-keypoint hand model per frame (with tracking) as JSON
//   train-svm  the blob SVR from CVAR folders and synthetic hands/distractors
//   bench      single-thread frames per second in the paper's three configurations (Table 2)
//   tip-stats  where the annotated tips sit relative to the depth image (the keypoint model's
//              measured defaults: depth behind the surface, inset from the finger's end)
#include "datasets/atomic_write.hpp"
#include "datasets/benchmark_layouts.hpp"
#include "datasets/cvar_loader.hpp"
#include "datasets/error.hpp"
#include "datasets/progress.hpp"
#include "datasets/provenance.hpp"
#include "eval/fingertip_visibility.hpp"
#include "models/fingertip/blob_training_set.hpp"
#include "models/fingertip/fingertip_evaluation.hpp"
#include "models/fingertip/hand_model_estimator.hpp"
#include "models/fingertip/speed_benchmark.hpp"
#include "models/fingertip/svm_training.hpp"
#include "models/fingertip/tip_annotation_stats.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

namespace fs = std::filesystem;
using namespace hf;
using namespace hf::fingertip;

namespace {

struct Common {
  std::string config_path, model_path, cvar_root = std::string(HANDFORGE_DEFAULT_CVAR_ROOT), json_path;
  std::vector<std::string> folders;
  std::uint64_t seed = 1;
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

CvarDataset open_cvar(const Common& c, const std::vector<std::string>& folders) {
  CvarOptions o;
  o.folders = folders;
  return CvarDataset(c.cvar_root, o);
}

eval::FingertipVisibility read_visibility(const Common& c, const CvarDataset& data) {
  eval::FingertipVisibility vis;
  for (const std::string& f : data.folders()) {
    const fs::path p = fs::path(c.cvar_root) / f / "visible_fingertips.txt";
    if (!fs::exists(p)) throw Error(fmt::format("{}: no such file (needed for the fingertip evaluation)", p.string()));
    eval::read_fingertip_visibility(p, vis);
  }
  return vis;
}

int run_eval(const Common& c, const std::string& predictions_path) {
  const HandModelEstimator est = make_estimator(c);
  const CvarDataset data = open_cvar(c, c.folders);
  const eval::FingertipVisibility vis = read_visibility(c, data);
  Progress progress("fingertips eval", data.size());
  const auto result = evaluate_fingertips(
      data, benchmark_joints("cvar").fingertips,
      [&](std::size_t i, const Frame&) { return vis.find(data.image_path(i).string()); }, est,
      !predictions_path.empty(), [&] { progress.tick(); });
  progress.finish();
  fmt::print("fingertip accuracy: visible tips within 15 mm, Hungarian one-to-one matching of unordered detections\n");
  fmt::print("classifier: {}\n", est.has_classifier() ? c.model_path : "none (every blob in the area window)");
  fmt::print("{:<7} {:>7} {:>9} {:>8} {:>8} {:>9} {:>8} {:>10} {:>8} {:>8}  {}\n", "folder", "frames", "hand", "visible",
             "correct", "accuracy", "paper", "precision", "ceiling", "surface", "role");
  auto row = [&](const FolderFingertipAccuracy& a) {
    const auto paper = paper_fingertip_accuracy(a.folder);
    const char* role = a.folder == "P1" || a.folder == "P3" ? "tuning" : (a.folder == "all" ? "" : "held out");
    fmt::print("{:<7} {:>7} {:>8.1f}% {:>8} {:>8} {:>8.1f}% {:>8} {:>9.1f}% {:>7.1f}% {:>7.1f}%  {}\n", a.folder, a.frames,
               a.frames ? 100.0 * a.frames_with_hand / a.frames : 0.0, a.visible_tips, a.correct_tips,
               100 * a.accuracy(), paper ? fmt::format("{:.1f}%", 100 * *paper) : std::string("-"), 100 * a.precision(),
               100 * a.depth_agreement(), 100 * a.surface_agreement(), role);
  };
  for (const auto& a : result.folders) row(a);
  row(result.total);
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
  const Provenance prov{"hf-fingertips eval", tool_version(), git_revision(), c.seed, effective_config(c, est)};
  if (!c.json_path.empty()) {
    nlohmann::json j{{"provenance", prov.to_json()},
                     {"metric", "fraction of visible fingertips with a detected fingertip within 15 mm (3D)"},
                     {"matching", "Hungarian one-to-one assignment: most correct tips, then least total distance"},
                     {"tuning_folders", {"P1", "P3"}},
                     {"paper_reference", "Table 1 of Real-Time Hand Model Estimation from Depth Images for Wearable AR Glasses"}};
    for (const auto& a : result.folders) j["folders"].push_back(a.to_json());
    j["all_folders"] = result.total.to_json();
    write_file_atomically(c.json_path, j.dump(2) + "\n");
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
    write_file_atomically(predictions_path, j.dump(1) + "\n");
  }
  return 0;
}

int run_predict(const Common& c, const std::string& out_path) {
  const HandModelEstimator est = make_estimator(c);
  const CvarDataset data = open_cvar(c, c.folders);
  FingertipTracker tracker(est.settings().tracker);
  nlohmann::json j{{"provenance", Provenance{"hf-fingertips predict", tool_version(), git_revision(), c.seed,
                                             effective_config(c, est)}.to_json()},
                   {"keypoint_names", HandModel::keypoint_names()},
                   {"frames", nlohmann::json::array()}};
  Progress progress("fingertips predict", data.size());
  std::string last_folder;
  std::size_t found = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Frame f = data.load(i);
    if (f.sequence != last_folder) tracker.reset();  // tracks do not cross sequences
    last_folder = f.sequence;
    HandModel m = est.estimate_tracked(f.depth, f.camera, tracker);
    found += m.found;
    nlohmann::json fj = m.to_json();
    fj["frame_id"] = f.id;
    j["frames"].push_back(std::move(fj));
    progress.tick();
  }
  progress.finish();
  write_file_atomically(out_path, j.dump(1) + "\n");
  fmt::print("{} frames, hand found in {}, predictions written to {}\n", data.size(), found, out_path);
  return 0;
}

int run_train(const Common& c, const std::string& out_path, std::size_t hands, std::size_t distractors,
              const SvrParameters& params) {
  SvmTrainingJob job;
  job.settings = load_settings(c);
  if (!c.folders.empty()) job.cvar_root = c.cvar_root;
  job.folders = c.folders;
  job.synthetic_hands = hands;
  job.synthetic_distractors = distractors;
  job.svr = params;
  job.seed = c.seed;
  job.out = out_path;
  job.tool = "hf-fingertips train-svm";
  job.extra_config = {{"config_file", c.config_path}};
  const SvmTrainingSummary s = run_svm_training(job);
  fmt::print("{}model written to {}\n", s.table(), out_path);
  if (!c.json_path.empty()) write_file_atomically(c.json_path, s.to_json().dump(2) + "\n");
  return 0;
}

int run_bench(const Common& c, std::size_t frames, int repeats) {
  const HandModelEstimator est = make_estimator(c);
  const auto results = run_speed_benchmark(est, cvar_camera(), frames, repeats, c.seed);
  fmt::print("single thread, synthetic 320x240 scenes (CVAR camera); paper: Intel i5-9600K, single thread\n");
  fmt::print("fps: frames over wall time; fps (CPU): over the thread's CPU time (what a shared machine does not inflate)\n");
  fmt::print("{:<20} {:>8} {:>10} {:>12} {:>11} {:>10} {:>10}\n", "configuration", "frames", "fps", "fps (CPU)",
             "paper fps", "hand found", "tips/frame");
  nlohmann::json j{{"provenance", Provenance{"hf-fingertips bench", tool_version(), git_revision(), c.seed,
                                             effective_config(c, est)}.to_json()},
                   {"paper_hardware", "Intel i5-9600K, single thread, no GPU (Table 2)"}};
  for (const auto& r : results) {
    fmt::print("{:<20} {:>8} {:>10.1f} {:>12.1f} {:>11.0f} {:>9.1f}% {:>10.2f}\n", r.configuration, r.frames,
               r.frames_per_second, r.frames_per_cpu_second, r.paper_fps, 100 * r.hand_found_fraction, r.mean_fingertips);
    j["configurations"].push_back({{"configuration", r.configuration}, {"frames", r.frames}, {"seconds", r.seconds},
                                   {"frames_per_second", r.frames_per_second},
                                   {"thread_cpu_seconds", r.cpu_seconds},
                                   {"frames_per_thread_cpu_second", r.frames_per_cpu_second},
                                   {"paper_frames_per_second", r.paper_fps},
                                   {"hand_found_fraction", r.hand_found_fraction},
                                   {"mean_fingertips_per_frame", r.mean_fingertips}});
  }
  if (!c.json_path.empty()) write_file_atomically(c.json_path, j.dump(2) + "\n");
  return 0;
}

int run_tip_stats(const Common& c, const TipAnnotationSettings& ts) {
  const HandModelEstimator est = make_estimator(c);
  const CvarDataset data = open_cvar(c, c.folders);
  const eval::FingertipVisibility vis = read_visibility(c, data);
  const BenchmarkJoints& joints = benchmark_joints("cvar");
  std::vector<int> dips;
  for (int t : joints.fingertips) dips.push_back(data.layout().parent(t));
  std::vector<TipAnnotationSample> samples;
  Progress progress("fingertips tip-stats", data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Frame f = data.load(i);
    if (const eval::FingertipFlags* flags = vis.find(data.image_path(i).string())) {
      eval::FingertipFlags visible = *flags;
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
    nlohmann::json j{{"provenance", Provenance{"hf-fingertips tip-stats", tool_version(), git_revision(), c.seed, cfg}.to_json()},
                     {"groups", nlohmann::json::array()}};
    for (const auto& s : summaries) j["groups"].push_back(s.to_json());
    write_file_atomically(c.json_path, j.dump(2) + "\n");
  }
  return 0;
}

void add_common(CLI::App* sub, Common& c, bool data) {
  sub->add_option("--config", c.config_path, "TOML settings file ([planes], [blobs], [classifier], [wrist], [fingertips], [tracker])");
  sub->add_option("--model", c.model_path, "blob SVR model file (from train-svm); without it no blob is rejected");
  sub->add_option("--json", c.json_path, "also write the figures as JSON to this file");
  sub->add_option("--seed", c.seed, "random seed (synthetic scenes)");
  if (data) {
    sub->add_option("--cvar", c.cvar_root, "CVAR root holding P1, P3, ...");
    sub->add_option("--folders", c.folders, "CVAR folders (default: all present)")->delimiter(',');
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hf-fingertips: the AR-glasses hand model estimator (5 fingertips, palm centre, 2 wrist points)"};
  app.require_subcommand(1);
  Common c;
  std::string predictions, out;
  std::size_t hands = 300, distractors = 300, frames = 100;
  int repeats = 3;
  SvrParameters svr;
  auto* ev = app.add_subcommand("eval", "per-folder fingertip accuracy beside the paper's Table 1");
  add_common(ev, c, true);
  ev->add_option("--predictions", predictions, "also write every frame's hand model as JSON");
  auto* pr = app.add_subcommand("predict", "write the 8-keypoint hand model of every frame (tracked) as JSON");
  add_common(pr, c, true);
  pr->add_option("--out", out, "predictions file (JSON)")->required();
  auto* tr = app.add_subcommand("train-svm", "train the blob SVR (EPS_SVR, RBF) and save it as a model file");
  add_common(tr, c, true);
  tr->add_option("--out", out, "model file (HDF5)")->required();
  tr->add_option("--synthetic-hands", hands, "synthetic hand scenes (positives)");
  tr->add_option("--synthetic-distractors", distractors, "synthetic non-hand scenes (negatives)");
  tr->add_option("--svr-c", svr.c, "SVR cost C");
  tr->add_option("--svr-gamma", svr.gamma, "RBF gamma (features in decimetres)");
  tr->add_option("--svr-epsilon", svr.epsilon, "SVR epsilon");
  auto* be = app.add_subcommand("bench", "single-thread frames per second in the paper's three configurations");
  add_common(be, c, false);
  be->add_option("--frames", frames, "synthetic scenes per configuration");
  be->add_option("--repeats", repeats, "passes over the scenes");
  TipAnnotationSettings tip_stats;
  auto* ts = app.add_subcommand("tip-stats", "where the annotated tips sit relative to the depth image (tune on P1, P3)");
  add_common(ts, c, true);
  ts->add_option("--depth-edge-mm", tip_stats.depth_edge_mm, "depth step that ends a finger seen against the palm");
  ts->add_option("--max-walk-mm", tip_stats.max_walk_mm, "longest walk to the finger's end");
  CLI11_PARSE(app, argc, argv);
  try {
    if (*ev) return run_eval(c, predictions);
    if (*pr) return run_predict(c, out);
    if (*tr) return run_train(c, out, hands, distractors, svr);
    if (*be) return run_bench(c, frames, repeats);
    if (*ts) return run_tip_stats(c, tip_stats);
  } catch (const std::exception& e) {
    std::cerr << "hf-fingertips: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
