#include "eval/eval_summary.hpp"

#include "datasets/camera.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::eval {

namespace {
using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json curve_json(const SuccessCurve& c) {
  json a = json::array();
  for (std::size_t i = 0; i < c.thresholds_mm.size(); ++i) a.push_back({c.thresholds_mm[i], c.fraction[i]});
  return a;
}

json stats_json(const ErrorStatistics& s) {
  return {{"mean_mm", s.mean_mm}, {"median_mm", s.median_mm}, {"std_mm", s.std_mm}, {"max_mm", s.max_mm},
          {"count", s.count},     {"failed", s.failed}};
}

json fingertip_json(const FingertipAccuracy& a) {
  return {{"visible_fingertips", a.visible_tips},
          {"correct_fingertips", a.correct_tips},
          {"accuracy", a.accuracy()}};
}

// Figures reported at round thresholds when the curve reaches them.
constexpr double kReportThresholdsMm[] = {10, 20, 30, 40, 50, 80};
}  // namespace

json method_summary_json(const MethodEvaluation& m) {
  json j;
  j["source"] = m.source;
  j["joint_set"] = m.joint_set;
  j["frames"] = m.frames.to_string();
  j["frame_count"] = m.frames.size();
  j["evaluated_joints"] = m.joint_names;
  // null when no frame could be scored (every prediction missing): a 0 would read as perfect.
  const bool scored = m.frame_mean_error.count > 0;
  j["mean_error_mm"] = scored ? json(m.frame_mean_error.mean_mm) : json(nullptr);
  j["median_error_mm"] = scored ? json(m.frame_mean_error.median_mm) : json(nullptr);
  j["std_error_mm"] = scored ? json(m.frame_mean_error.std_mm) : json(nullptr);
  j["frame_mean_error_statistics"] = stats_json(m.frame_mean_error);
  j["joint_error_statistics"] = stats_json(m.joint_error);
  j["failed_joint_predictions"] = m.joint_error.failed;
  j["failed_frames"] = m.frame_mean_error.failed;
  j["frames_without_ground_truth"] = m.frames_without_ground_truth;
  json per_joint = json::object(), per_joint_failed = json::object();
  for (std::size_t k = 0; k < m.joint_names.size(); ++k) {
    per_joint[m.joint_names[k]] = m.per_joint[k].count ? json(m.per_joint[k].mean_mm) : json(nullptr);
    per_joint_failed[m.joint_names[k]] = m.per_joint[k].failed;
  }
  j["per_joint_mean_mm"] = per_joint;
  j["per_joint_failed_predictions"] = per_joint_failed;
  j["max_error_success"] = curve_json(m.max_error_success);
  j["mean_error_success"] = curve_json(m.mean_error_success);
  j["joint_success"] = curve_json(m.joint_success);
  j["area_under_curve"] = {{"max_error_success", m.max_error_success.area_under_curve},
                           {"mean_error_success", m.mean_error_success.area_under_curve},
                           {"joint_success", m.joint_success.area_under_curve}};
  json at = json::object();
  for (double t : kReportThresholdsMm)
    if (!m.max_error_success.thresholds_mm.empty() && t >= m.max_error_success.thresholds_mm.front() &&
        t <= m.max_error_success.thresholds_mm.back())
      at[fmt::format("{:g}", t)] = m.max_error_success.fraction_at(t);
  j["max_error_success_at_threshold_mm"] = at;
  json seq = json::object();
  for (const SequenceSummary& s : m.per_sequence) {
    json sj = {{"frame_count", s.frame_count},
               {"mean_error_mm", number_or_null(s.frame_mean_error.count ? s.frame_mean_error.mean_mm : NAN)},
               {"mean_fingertip_error_mm",
                number_or_null(s.frame_fingertip_error.count ? s.frame_fingertip_error.mean_mm : NAN)},
               {"failed_frames", s.frame_mean_error.failed}};
    if (s.fingertip_detection) sj["fingertip_detection"] = fingertip_json(*s.fingertip_detection);
    seq[s.name.empty() ? "(unnamed)" : s.name] = sj;
  }
  j["per_sequence"] = seq;
  if (m.fingertip_detection) j["fingertip_detection"] = fingertip_json(*m.fingertip_detection);
  return j;
}

json summary_json(const EvalRun& run, const core::Provenance& provenance) {
  json j;
  j["provenance"] = provenance.to_json();
  j["dataset"] = run.config.dataset;
  j["joint_set"] = run.gt.poses.joint_set;
  const datasets::Camera& c = run.gt.camera;
  j["camera"] = {{"name", c.name}, {"fx_px", c.fx_px}, {"fy_px", c.fy_px}, {"cx_px", c.cx_px},
                 {"cy_px", c.cy_px}, {"y_up", c.y_up}};
  j["ground_truth"] = {{"sources", run.gt.sources}, {"frame_count", run.gt.poses.size()}};
  j["thresholds_mm"] = {{"min_mm", run.config.thresholds.min_mm},
                        {"max_mm", run.config.thresholds.max_mm},
                        {"step_mm", run.config.thresholds.step_mm}};
  j["fingertip_radius_mm"] = run.config.fingertip_radius_mm;
  j["method_order"] = json::array();
  j["methods"] = json::object();
  for (const MethodEvaluation& m : run.methods) {
    j["method_order"].push_back(m.name);
    j["methods"][m.name] = method_summary_json(m);
  }
  return j;
}

std::string summary_table(const json& s) {
  std::string out = fmt::format("{} ({} joints, {} ground-truth frames)\n", s.value("dataset", ""),
                                s.value("joint_set", ""), s["ground_truth"].value("frame_count", 0));
  const auto at = [](const json& m, const char* t) {
    const json& a = m["max_error_success_at_threshold_mm"];
    return a.contains(t) ? fmt::format("{:.4f}", a[t].get<double>()) : std::string("-");
  };
  const auto num = [](const json& x) { return x.is_null() ? std::string("-") : fmt::format("{:.3f}", x.get<double>()); };
  out += fmt::format("{:<24} {:>9} {:>9} {:>10} {:>8} {:>9} {:>9} {:>8} {:>7}\n", "method", "frames", "mean mm",
                     "median mm", "std mm", "max<=20", "max<=40", "AUC max", "failed");
  for (const auto& name : s["method_order"]) {
    const json& m = s["methods"][name.get<std::string>()];
    out += fmt::format("{:<24} {:>9} {:>9} {:>10} {:>8} {:>9} {:>9} {:>8.4f} {:>7}\n", name.get<std::string>(),
                       m["frames"].get<std::string>(), num(m["mean_error_mm"]), num(m["median_error_mm"]),
                       num(m["std_error_mm"]), at(m, "20"), at(m, "40"),
                       m["area_under_curve"]["max_error_success"].get<double>(),
                       m["failed_joint_predictions"].get<std::size_t>());
  }
  out += fmt::format("\n{:<24} {:<16} {:>7} {:>9} {:>10} {:>12}\n", "method", "sequence", "frames", "mean mm",
                     "tips mm", "tips<=15mm");
  for (const auto& name : s["method_order"]) {
    const json& m = s["methods"][name.get<std::string>()];
    for (const auto& [seq, v] : m["per_sequence"].items()) {
      const std::string det =
          v.contains("fingertip_detection") ? fmt::format("{:.4f}", v["fingertip_detection"]["accuracy"].get<double>()) : "-";
      out += fmt::format("{:<24} {:<16} {:>7} {:>9} {:>10} {:>12}\n", name.get<std::string>(), seq,
                         v["frame_count"].get<std::size_t>(), num(v["mean_error_mm"]), num(v["mean_fingertip_error_mm"]),
                         det);
    }
  }
  return out;
}

}  // namespace hf::eval
