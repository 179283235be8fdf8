// hf-predict: run a trained model over a dataset and write the predictions hf-eval reads.
//   --method rdf (default): the per-pixel hand-part forest over dataset packs: per-pixel labels,
//     per-part mean-shift joints, HDF5 predictions and community-format text.
//   --method fingertips: the AR-glasses hand model estimator over any dataset (CVAR by default).
//   bench: single-thread frames per second of the AR-glasses estimator in the paper's three
//     configurations (Table 2).
#include "datasets/core/atomic_write.hpp"

#include "datasets/core/error.hpp"
#include "eval/predict/bench/fingertip_speed_bench.hpp"
#include "eval/predict/fingertip_prediction_run.hpp"
#include "eval/predict/rdf_prediction_run.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <optional>

int main(int argc, char** argv) {
  CLI::App app{"hf-predict: run a trained model (--method rdf: hand-part forest over packs; --method fingertips: the "
               "AR-glasses fingertip estimator over a dataset) and write HDF5 predictions for hf-eval"};
  std::string method = "rdf";
  hf::eval::RdfPredictionJob job;
  hf::eval::FingertipPredictionJob tips;
  std::string json_path, out, text_out;
  std::vector<std::string> folders;
  std::optional<double> radius, filter_radius, filter_gate;
  app.add_option("--method", method, "rdf (default) or fingertips")->check(CLI::IsMember({"rdf", "fingertips"}));
  app.require_subcommand(0, 1);
  app.add_option("--out", out, "HDF5 predictions for hf-eval (joints in the data's joint layout)");
  app.add_option("--text", text_out, "also write the joints as community-format text (J x u v d per line)");
  app.add_option("--json", json_path, "also write the figures as JSON to this file");
  // rdf
  app.add_option("--model", job.model, "rdf: model file from hf-train rdf");
  app.add_option("--data", job.data, "rdf: dataset pack(s) to label (repeatable)");
  app.add_option("--labels", job.labels_out, "rdf: also write the per-pixel labels as a dataset pack (depth, predicted parts, joints)");
  app.add_option("--max-pixels", job.labelling.max_pixels, "rdf: classify a random subset of this many hand pixels per frame (0 = all)");
  app.add_option("--seed", job.labelling.seed, "rdf: seed of the pixel subset");
  app.add_option("--segment-radius-mm", radius, "rdf: hand = valid pixels within this radius of the joints' centre (default: the model's)");
  app.add_option("--filter-radius-mm", filter_radius,
                 "rdf: radius of the depth-gated posterior filter before the argmax, 0 = off (default: the model's)");
  app.add_option("--filter-depth-gate-mm", filter_gate, "rdf: the filter's depth gate (default: the model's)");
  app.add_option("--bandwidth-mm", job.mean_shift.bandwidth_mm, "rdf: mean-shift kernel bandwidth (default 20)");
  app.add_option("--min-probability", job.mean_shift.min_probability, "rdf: points below this part probability are left out (default 0.2)");
  // fingertips
  app.add_option("--dataset", tips.dataset, "fingertips: dataset name (cvar, icvl, nyu, dexter1, mshd, pack; default cvar)");
  app.add_option("--root", tips.root, "fingertips: dataset root (or the pack file)");
  app.add_option("--folders", folders, "fingertips: sequences/folders to read (e.g. P1 P3; default all)");
  app.add_option("--settings", tips.settings_toml, "fingertips: estimator settings TOML (default: the built-in defaults)");
  app.add_option("--svm-model", tips.classifier_model, "fingertips: blob classifier from hf-train svm (default: none)");
  app.add_option("--keypoints", tips.keypoints_out, "fingertips: also write every frame's 8-keypoint hand model as JSON");
  app.add_flag("!--no-tracking", tips.tracked, "fingertips: do not hold occluded tips at their last position");
  CLI::App* bench = app.add_subcommand("bench", "single-thread frames per second of the AR-glasses estimator in the paper's three configurations");
  std::string bench_settings, bench_model, bench_json;
  std::size_t bench_frames = 100;
  int bench_repeats = 3;
  std::uint64_t bench_seed = 1;
  bench->add_option("--settings", bench_settings, "estimator settings TOML (default: the built-in defaults)");
  bench->add_option("--svm-model", bench_model, "blob classifier from hf-train svm (default: none)");
  bench->add_option("--frames", bench_frames, "synthetic scenes per configuration")->check(CLI::Range(std::size_t{1}, std::size_t{100000}));
  bench->add_option("--repeats", bench_repeats, "passes over the scenes")->check(CLI::Range(1, 1000));
  bench->add_option("--seed", bench_seed, "seed of the synthetic scenes");
  bench->add_option("--json", bench_json, "also write the figures as JSON to this file");
  CLI11_PARSE(app, argc, argv);
  try {
    if (bench->parsed()) {
      std::optional<hf::fingertip::BlobClassifier> clf;
      if (!bench_model.empty()) clf = hf::fingertip::BlobClassifier::load(bench_model);
      const hf::fingertip::HandModelEstimator est(
          bench_settings.empty() ? hf::fingertip::EstimatorSettings{} : hf::fingertip::EstimatorSettings::from_toml_file(bench_settings),
          std::move(clf));
      const nlohmann::json config{{"settings", est.settings().to_json()}, {"settings_file", bench_settings},
                                  {"svm_model", bench_model}, {"frames", bench_frames}, {"repeats", bench_repeats}};
      const nlohmann::json j = hf::fingertip::run_speed_benchmark_report(est, bench_frames, bench_repeats, bench_seed, config);
      if (!bench_json.empty()) hf::write_file_atomically(bench_json, j.dump(2) + "\n");
      return 0;
    }
    if (out.empty()) throw hf::Error("--out is required");
    if (method == "fingertips") {
      if (tips.root.empty()) throw hf::Error("--method fingertips needs --root");
      tips.options.sequences = folders;
      tips.out = out;
      tips.text_out = text_out;
      const hf::eval::FingertipPredictionSummary s = hf::eval::run_fingertip_prediction(tips);
      fmt::print("{}", s.table());
      fmt::print("wrote {}\n", out);
      if (!json_path.empty()) hf::write_file_atomically(json_path, s.to_json().dump(2) + "\n");
      return 0;
    }
    if (job.model.empty() || job.data.empty()) throw hf::Error("--method rdf needs --model and --data");
    job.out = out;
    job.text_out = text_out;
    if (radius) job.segment_like_training = false, job.labelling.segmentation.radius_mm = *radius;
    if (filter_radius && (*filter_radius < 0 || *filter_radius > 200)) throw hf::Error("--filter-radius-mm must be in [0, 200]");
    if (filter_gate && *filter_gate <= 0) throw hf::Error("--filter-depth-gate-mm must be > 0");
    job.filter_radius_mm = filter_radius, job.filter_depth_gate_mm = filter_gate;
    if (job.mean_shift.bandwidth_mm <= 0) throw hf::Error("--bandwidth-mm must be > 0");
    if (job.labelling.max_pixels < 0) throw hf::Error("--max-pixels must be >= 0");
    const hf::eval::RdfPredictionSummary s = hf::eval::run_rdf_prediction(job);
    fmt::print("{}", s.table());
    fmt::print("wrote {}\n", out);
    if (!json_path.empty()) hf::write_file_atomically(json_path, s.to_json().dump(2) + "\n");
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hf-predict: error: {}\n", e.what());
    return 1;
  }
}
