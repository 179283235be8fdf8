#include "eval/eval_run.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/dataset_registry.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <set>

namespace hf::eval {

std::vector<std::string> expand_joint_subset(const std::vector<std::string>& names, const std::string& joint_set) {
  std::vector<std::string> out;
  const datasets::BenchmarkJoints& b = datasets::benchmark_joints(joint_set);
  for (const std::string& n : names) {
    if (n == "fingertips") {
      for (int t : b.fingertips) out.push_back(b.layout.joint_name(t));
    } else {
      out.push_back(n);
    }
  }
  return out;
}

MethodEvaluation evaluate_predictions(const MethodSpec& spec, const datasets::PoseSet& pred, const datasets::GroundTruth& gt,
                                      const EvalConfig& config, const FingertipVisibility* visibility) {
  const std::string who = fmt::format("method '{}' ({})", spec.name, spec.file.string());
  const std::optional<FrameRangeSpec>& range_spec = spec.frames ? spec.frames : config.frames;
  FrameRange range{0, gt.poses.size()};
  if (range_spec) range = resolve(*range_spec, gt.poses.size(), who);
  if (pred.size() != range.size()) {
    if (range_spec)
      throw core::Error(fmt::format("{}: {} predicted frames but the frame range {} holds {} ground-truth frames", who,
                              pred.size(), range.to_string(), range.size()));
    throw core::Error(fmt::format("{}: {} predicted frames but {} ground-truth frames; if the file covers only part of the "
                            "set, say which (NAME=FILE@BEGIN:END or --frames BEGIN:END)",
                            who, pred.size(), gt.poses.size()));
  }
  EvaluationOptions options;
  options.thresholds = config.thresholds;
  options.joints = expand_joint_subset(config.joints, gt.poses.joint_set);
  options.fingertip_radius_mm = config.fingertip_radius_mm;
  options.visibility = visibility;
  return evaluate_method(spec.name, spec.file.string(), datasets::select_frames(gt.poses, range.begin, range.end), range, pred,
                         options);
}

EvalRun run_evaluation(const EvalConfig& config) {
  config.thresholds.check("thresholds");
  if (config.methods.empty()) throw core::Error("no predictions to evaluate (give --pred NAME=FILE)");
  std::set<std::string> names;
  for (const MethodSpec& m : config.methods)
    if (!names.insert(m.name).second) throw core::Error(fmt::format("--pred: method name '{}' is given twice", m.name));
  EvalRun run;
  run.config = config;
  run.gt = datasets::load_ground_truth({config.dataset, config.gt, config.split});
  FingertipVisibility visibility;
  for (const auto& p : config.visibility) read_fingertip_visibility(p, visibility);
  // Visibility that names none of the ground truth's frames would score "0 of 0 tips": an error.
  if (!config.visibility.empty()) {
    const auto& ids = run.gt.poses.frame_ids;
    if (std::none_of(ids.begin(), ids.end(), [&](const std::string& id) { return visibility.find(id) != nullptr; }))
      throw core::Error(fmt::format("--visibility {}: covers none of the {} ground-truth frames (frame ids like '{}')",
                                    config.visibility.front().string(), ids.size(), ids.empty() ? "" : ids.front()));
  }
  const std::string& label_joint_set = datasets::dataset_entry(config.dataset).label_joint_set;
  for (const MethodSpec& spec : config.methods) {
    const datasets::PoseSet pred = load_method_predictions(spec, run.gt.camera, label_joint_set, run.gt.poses.joint_set);
    run.methods.push_back(
        evaluate_predictions(spec, pred, run.gt, config, config.visibility.empty() ? nullptr : &visibility));
    run.predictions.push_back(pred);
  }
  return run;
}

}  // namespace hf::eval
