#include "eval/method_evaluation.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>

namespace hf::eval {

std::vector<double> cumulative_moving_average(const std::vector<double>& values) {
  std::vector<double> out(values.size(), std::numeric_limits<double>::quiet_NaN());
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i])) {
      sum += values[i];
      ++n;
    }
    if (n) out[i] = sum / static_cast<double>(n);
  }
  return out;
}

namespace {
std::vector<int> selected_joints(const datasets::PoseSet& gt, const std::vector<std::string>& names) {
  std::vector<int> idx;
  if (names.empty()) {
    for (int j = 0; j < gt.joint_count; ++j) idx.push_back(j);
    return idx;
  }
  const datasets::JointLayout& layout = datasets::benchmark_joints(gt.joint_set).layout;
  for (const std::string& n : names) {
    const int j = layout.find(n);
    if (j < 0)
      throw core::Error(fmt::format("joint subset: joint set '{}' has no joint '{}' (its joints: {})", gt.joint_set, n,
                              fmt::join(layout.joint_names(), ", ")));
    idx.push_back(j);
  }
  return idx;
}

std::vector<double> collect(const JointErrors& e, const std::vector<int>& joints) {
  std::vector<double> out;
  out.reserve(e.frame_count() * joints.size());
  for (std::size_t f = 0; f < e.frame_count(); ++f)
    for (int j : joints) out.push_back(e.at(f, j));
  return out;
}
}  // namespace

MethodEvaluation evaluate_method(const std::string& name, const std::string& source, const datasets::PoseSet& gt,
                                 const FrameRange& frames, const datasets::PoseSet& pred, const EvaluationOptions& options) {
  options.thresholds.check("thresholds");
  if (frames.size() != gt.size())
    throw core::Error(fmt::format("method '{}': frame range {} holds {} frames but {} ground-truth frames were given", name,
                            frames.to_string(), frames.size(), gt.size()));
  MethodEvaluation m;
  m.name = name;
  m.source = source;
  m.joint_set = gt.joint_set;
  m.frames = frames;
  m.frame_ids = gt.frame_ids;
  m.sequences = gt.sequences;
  m.joint_indices = selected_joints(gt, options.joints);
  const datasets::JointLayout& layout = datasets::benchmark_joints(gt.joint_set).layout;
  for (int j : m.joint_indices) m.joint_names.push_back(layout.joint_name(j));
  try {
    m.errors = joint_errors(gt, pred);
  } catch (const core::Error& e) {
    throw core::Error(fmt::format("method '{}' ({}): {}", name, source, e.what()));
  }

  m.frame_mean_error_mm = frame_mean_error_mm(m.errors, m.joint_indices);
  m.frame_max_error_mm = frame_max_error_mm(m.errors, m.joint_indices);
  m.cumulative_mean_error_mm = cumulative_moving_average(m.frame_mean_error_mm);
  for (double e : m.frame_mean_error_mm) m.frames_without_ground_truth += std::isnan(e) ? 1 : 0;
  for (int j : m.joint_indices) m.per_joint.push_back(error_statistics(collect(m.errors, {j})));
  m.frame_mean_error = error_statistics(m.frame_mean_error_mm);
  const std::vector<double> all = collect(m.errors, m.joint_indices);
  m.joint_error = error_statistics(all);

  const std::vector<double> t = options.thresholds.values_mm();
  m.max_error_success = success_curve(m.frame_max_error_mm, t);
  m.mean_error_success = success_curve(m.frame_mean_error_mm, t);
  m.joint_success = success_curve(all, t);

  // Per sequence: mean error, mean fingertip error and fingertip detection.
  const std::vector<int>& tips = datasets::benchmark_joints(gt.joint_set).fingertips;
  const std::vector<double> frame_tip_mm = frame_mean_error_mm(m.errors, tips);
  std::map<std::string, std::size_t> seq_index;
  std::vector<std::vector<double>> seq_mean, seq_tip;
  std::vector<FingertipAccuracy> seq_detect;
  std::vector<bool> seq_has_visibility;
  if (options.visibility) m.fingertip_detection = FingertipAccuracy{};
  for (std::size_t f = 0; f < gt.size(); ++f) {
    auto [it, inserted] = seq_index.emplace(gt.sequences[f], m.per_sequence.size());
    if (inserted) {
      m.per_sequence.push_back({gt.sequences[f], 0, {}, {}, std::nullopt});
      seq_mean.emplace_back();
      seq_tip.emplace_back();
      seq_detect.emplace_back();
      seq_has_visibility.push_back(false);
    }
    const std::size_t s = it->second;
    ++m.per_sequence[s].frame_count;
    seq_mean[s].push_back(m.frame_mean_error_mm[f]);
    seq_tip[s].push_back(frame_tip_mm[f]);
    if (!options.visibility) continue;
    const FingertipFlags* flags = options.visibility->find(gt.frame_ids[f]);
    if (!flags) continue;
    std::vector<Eigen::Vector3d> g, p;
    std::vector<std::uint8_t> vis;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < tips.size(); ++k) {
      // A tip without valid ground truth cannot be judged, whatever the flag says.
      vis.push_back((*flags)[k] && gt.is_valid(f, tips[k]) ? 1 : 0);
      g.push_back(gt.joint(f, tips[k]));
      // Unordered detections are a list: slots without a detection are left out rather than passed
      // on as NaN places to match.
      if (pred.is_valid(f, tips[k])) p.push_back(pred.joint(f, tips[k]));
      else if (!pred.fingertips_unordered) p.push_back(Eigen::Vector3d::Constant(nan));
    }
    const FingertipMatch match = match_fingertips(g, vis, p, options.fingertip_radius_mm,
                                                  pred.fingertips_unordered ? FingertipMatching::kHungarian
                                                                            : FingertipMatching::kByIndex);
    seq_detect[s].add(match);
    seq_has_visibility[s] = true;
    m.fingertip_detection->add(match);
  }
  for (std::size_t s = 0; s < m.per_sequence.size(); ++s) {
    m.per_sequence[s].frame_mean_error = error_statistics(seq_mean[s]);
    m.per_sequence[s].frame_fingertip_error = error_statistics(seq_tip[s]);
    if (seq_has_visibility[s]) m.per_sequence[s].fingertip_detection = seq_detect[s];
  }
  return m;
}

}  // namespace hf::eval
