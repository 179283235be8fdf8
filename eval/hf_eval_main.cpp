// hf-eval: score predictions against ground truth (summary.json, CSV curves, PNG/SVG plots, HTML);
// `hf-eval report DIR` (re)writes the HTML page, `hf-eval bench` times the evaluation, and
// `hf-eval fingertips` / `hf-eval tip-stats` evaluate the AR-glasses estimator per CVAR folder.
#include "datasets/community_format.hpp"
#include "datasets/core/atomic_write.hpp"

#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/tool_cli.hpp"
#include "datasets/core/tool_init.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/core/setting_limits.hpp"
#include "eval/bench/eval_bench.hpp"
#include "eval/eval_config.hpp"
#include "eval/eval_outputs.hpp"
#include "eval/eval_run.hpp"
#include "eval/eval_summary.hpp"
#include "eval/fingertip_commands.hpp"
#include "eval/html_report.hpp"

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <fmt/format.h>
#include <map>

namespace {

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = std::min(s.find(',', start), s.size());
    if (comma > start) out.push_back(s.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  hf::core::init_tool();
  CLI::App app{"hf-eval: per-joint 3D error, success curves (max / mean / per-joint), per-frame and per-sequence "
               "figures and fingertip accuracy for one or more methods; writes summary.json, CSV, PNG/SVG plots and "
               "an HTML report. Subcommands: report, bench, and the AR-glasses estimator's CVAR evaluation "
               "(fingertips, tip-stats)"};
  app.require_subcommand(0, 1);
  hf::core::cli::add_common_flags(app, {.threads = true});
  namespace cli = hf::core::cli;
  std::string config_path, dataset, split, out, frames, joints, json_path;
  std::vector<std::string> gt, preds, pred_sets, pred_formats, visibility;
  std::optional<double> t_min, t_max, t_step, radius;
  bool no_plots = false, no_html = false;
  std::optional<int> worst;
  app.add_option("--config", config_path, "TOML file with every setting (see eval/eval_example.toml); flags override it");
  app.add_option("--dataset", dataset, "benchmark preset: icvl, nyu, cvar, dexter1, mshd (camera and label joint set of their community-format files), or synthetic (hf-label synth packs, 21 canonical joints); datasets/dataset_registry.hpp");
  app.add_option("--gt", gt, "ground truth: community-format label file, dataset root or dataset pack (repeatable, joined in order)");
  app.add_option("--root", gt, "dataset root read by its loader (the same as --gt DIR)");
  app.add_option("--split", split, "split for a dataset root (default: the loader's, test for ICVL and NYU)");
  app.add_option("--pred", preds, "NAME=FILE or NAME=FILE@BEGIN:END: community-format text or handforge HDF5 predictions (repeatable)");
  app.add_option("--pred-joint-set", pred_sets, "NAME=SET: joint set of method NAME's text file when it is not the dataset's (e.g. canonical)");
  app.add_option("--pred-format", pred_formats,
                 "NAME=uvd|xyz: what method NAME's text file holds (default uvd, refused when most joints fall outside the image)");
  app.add_option("--out", out, "output folder");
  app.add_option("--frame-range", frames, "BEGIN:END ground-truth frames for methods without their own range (0-based, END exclusive)");
  app.add_option("--joints", joints, "comma-separated joint names to evaluate ('fingertips' = the five tips); default all");
  app.add_option("--threshold-min-mm", t_min, "first success-curve threshold (default 0)")
      ->check(cli::in_range(0.0, hf::eval::kMaxThresholdMm));
  app.add_option("--threshold-max-mm", t_max, "last success-curve threshold (default 80)")
      ->check(cli::in_range(0.0, hf::eval::kMaxThresholdMm));
  app.add_option("--threshold-step-mm", t_step, "threshold step (default 1)")->check(cli::in_range(0.0, hf::eval::kMaxThresholdMm, true));
  app.add_option("--visibility", visibility, "visible_fingertips.txt of a CVAR folder: enables fingertip detection accuracy (repeatable)");
  app.add_option("--fingertip-radius-mm", radius, "a visible tip is detected when predicted within this distance (default 15)")
      ->check(cli::in_range(0.0, hf::eval::kMaxFingertipRadiusMm, true));
  app.add_flag("--no-plots", no_plots, "skip the gnuplot figures");
  app.add_option("--worst-frames", worst, fmt::format("per method, draw this many worst frames (by max joint error) with the figures, 0..{} (default 6)", hf::eval::kMaxWorstFrames))
      ->check(CLI::Range(0, hf::eval::kMaxWorstFrames));
  app.add_flag("--no-html", no_html, "skip report.html");
  app.add_option("--json", json_path, "also write the summary figures as JSON to this file");

  CLI::App* report = app.add_subcommand("report", "write DIR/report.html from DIR/summary.json and the figures beside it");
  std::string report_dir;
  report->add_option("DIR", report_dir, "an hf-eval output folder")->required();

  CLI::App* bench = app.add_subcommand("bench", "time the evaluation of 8,252 frames x 14 joints x 5 methods (every curve)");
  hf::eval::EvalBenchmarkOptions bopt;
  std::string bench_json;
  bench->add_option("--frames", bopt.frames, "frames per method")->check(cli::in_range(std::size_t{1}, hf::core::kMaxFrames));
  bench->add_option("--methods", bopt.methods, "methods")->check(cli::in_range(1, 100));
  bench->add_option("--repeats", bopt.repeats, "timed repeats (best and median are reported)")->check(cli::in_range(1, 1000));
  bench->add_option("--seed", bopt.seed, "seed of the synthetic poses")->check(cli::in_range(std::uint64_t{0}, hf::core::kMaxSeed));
  bench->add_option("--json", bench_json, "also write the timings as JSON to this file");
  const hf::eval::FingertipCommands fingertip_commands(app);
  if (const std::optional<int> code = hf::core::cli::parse_tool(app, argc, argv)) return *code;

  try {
    if (fingertip_commands.run()) return 0;
    if (*report) {
      const auto path = hf::eval::write_html_report(report_dir);
      fmt::print("wrote {}\n", path.string());
      return 0;
    }
    if (*bench) {
      hf::core::check_outputs_distinct({}, {.files = {{"--json", bench_json}}});
      const auto r = hf::eval::run_eval_benchmark(bopt);
      fmt::print("{:<10} {:>7} {:>8} {:>8} {:>12} {:>14}\n", "frames", "joints", "methods", "repeats", "best s",
                 "median s");
      fmt::print("{:<10} {:>7} {:>8} {:>8} {:>12.4f} {:>14.4f}\n", r.options.frames, r.joints, r.options.methods,
                 r.options.repeats, r.best_seconds, r.median_seconds);
      if (!bench_json.empty()) {
        nlohmann::json j = hf::eval::to_json(r);
        const nlohmann::json config = {
            {"frames", bopt.frames}, {"methods", bopt.methods}, {"repeats", bopt.repeats}, {"seed", bopt.seed}};
        j["provenance"] = hf::core::Provenance{"hf-eval bench", hf::core::tool_version(), hf::core::git_revision(), bopt.seed, config}.to_json();
        hf::core::write_file_atomically(bench_json, j.dump(2) + "\n");
      }
      return 0;
    }

    hf::eval::EvalConfig c = config_path.empty() ? hf::eval::EvalConfig{} : hf::eval::read_eval_config(config_path);
    if (!dataset.empty()) c.dataset = dataset;
    if (!gt.empty()) c.gt.assign(gt.begin(), gt.end());
    if (!split.empty()) c.split = split;
    if (!preds.empty()) {
      c.methods.clear();
      for (const std::string& p : preds) c.methods.push_back(hf::eval::parse_method_spec(p));
    }
    // NAME=VALUE flags about one method: `set` stores VALUE in every method named NAME.
    const auto for_named_method = [&](const char* flag, const std::string& text, const char* expected,
                                      const std::function<void(hf::eval::MethodSpec&, const std::string&)>& set) {
      const auto eq = text.find('=');
      if (eq == std::string::npos) throw hf::core::Error(fmt::format("{} '{}': expected {}", flag, text, expected));
      bool found = false;
      for (auto& m : c.methods)
        if (m.name == text.substr(0, eq)) {
          set(m, text.substr(eq + 1));
          found = true;
        }
      if (!found) throw hf::core::Error(fmt::format("{} '{}': no method named '{}'", flag, text, text.substr(0, eq)));
    };
    for (const std::string& ps : pred_sets)
      for_named_method("--pred-joint-set", ps, "NAME=SET", [](hf::eval::MethodSpec& m, const std::string& v) { m.joint_set = v; });
    for (const std::string& pf : pred_formats) {
      if (const auto eq = pf.find('='); eq != std::string::npos) try {
          hf::datasets::text_joint_format(pf.substr(eq + 1));
        } catch (const hf::core::Error& e) {
          throw hf::core::Error(fmt::format("--pred-format '{}': {}", pf, e.what()));
        }
      for_named_method("--pred-format", pf, "NAME=uvd or NAME=xyz", [](hf::eval::MethodSpec& m, const std::string& v) { m.text_format = v; });
    }
    if (!out.empty()) c.out = out;
    if (!frames.empty()) c.frames = hf::eval::parse_frame_range(frames, "--frame-range");
    if (!joints.empty()) c.joints = split_commas(joints);
    if (t_min) c.thresholds.min_mm = *t_min;
    if (t_max) c.thresholds.max_mm = *t_max;
    if (t_step) c.thresholds.step_mm = *t_step;
    if (!visibility.empty()) c.visibility.assign(visibility.begin(), visibility.end());
    if (radius) c.fingertip_radius_mm = *radius;
    if (no_plots) c.plots = false;
    if (worst) c.worst_frames = *worst;
    if (no_html) c.html = false;
    if (c.out.empty()) throw hf::core::Error("no output folder: give --out DIR (or out = \"DIR\" in the config)");
    std::vector<hf::core::PathFlag> inputs = {{"--config", config_path}};
    for (const auto& g : c.gt) inputs.push_back({"--gt", g});
    for (const auto& m : c.methods) inputs.push_back({"--pred " + m.name, m.file});
    for (const auto& v : c.visibility) inputs.push_back({"--visibility", v});
    hf::core::check_outputs_distinct(inputs, {.files = {{"--json", json_path}}, .folders = {{"--out", c.out}}});

    const hf::eval::EvalRun run = hf::eval::run_evaluation(c);
    for (const std::string& note : run.gt.notes) fmt::print("note: {}\n", note);
    const hf::core::Provenance prov{"hf-eval", hf::core::tool_version(), hf::core::git_revision(), 0, c.to_json()};
    const hf::eval::EvalOutputs outputs = hf::eval::write_evaluation_outputs(run, prov, c.out);
    fmt::print("{}", hf::eval::summary_table(outputs.summary));
    fmt::print("\nwrote {} files to {}\n", outputs.files.size(), c.out.string());
    if (!json_path.empty()) hf::core::write_file_atomically(json_path, outputs.summary.dump(2) + "\n");
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hf-eval: error: {}\n", e.what());
    return 1;
  }
}
