#include "eval/evaluation_csv.hpp"

#include "datasets/core/atomic_write.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::eval {

namespace fs = std::filesystem;

std::string file_name_part(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "_" : out;
}

namespace {
// CSV field: quoted when it holds a comma, quote or newline.
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  q += '"';
  return q;
}

std::string number(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return "inf";
  return fmt::format("{:.6f}", v);
}

std::string curve_csv(const EvalRun& run, const SuccessCurve MethodEvaluation::*curve) {
  std::string out = "threshold_mm";
  for (const MethodEvaluation& m : run.methods) out += fmt::format(",{}", field(m.name));
  out += '\n';
  const std::vector<double> t = run.config.thresholds.values_mm();
  for (std::size_t i = 0; i < t.size(); ++i) {
    out += fmt::format("{:g}", t[i]);
    for (const MethodEvaluation& m : run.methods) out += fmt::format(",{:.6f}", (m.*curve).fraction[i]);
    out += '\n';
  }
  return out;
}
}  // namespace

std::vector<fs::path> write_evaluation_csv(const EvalRun& run, const fs::path& dir) {
  std::vector<fs::path> written;
  const auto put = [&](const std::string& name, const std::string& content) {
    core::write_file_atomically(dir / name, content);
    written.push_back(dir / name);
  };
  put("max_error_success.csv", curve_csv(run, &MethodEvaluation::max_error_success));
  put("mean_error_success.csv", curve_csv(run, &MethodEvaluation::mean_error_success));
  put("joint_success.csv", curve_csv(run, &MethodEvaluation::joint_success));

  std::string pj = "joint";
  for (const MethodEvaluation& m : run.methods) pj += fmt::format(",{}", field(m.name));
  pj += '\n';
  if (!run.methods.empty()) {
    const MethodEvaluation& first = run.methods.front();
    for (std::size_t k = 0; k < first.joint_names.size(); ++k) {
      pj += field(first.joint_names[k]);
      for (const MethodEvaluation& m : run.methods)
        pj += fmt::format(",{}", m.per_joint[k].count ? number(m.per_joint[k].mean_mm) : std::string());
      pj += '\n';
    }
    pj += "mean";
    for (const MethodEvaluation& m : run.methods)
      pj += fmt::format(",{}", m.frame_mean_error.count ? number(m.frame_mean_error.mean_mm) : std::string());
    pj += '\n';
  }
  put("per_joint_mean_error.csv", pj);

  std::string ps = "method,sequence,frames,mean_error_mm,mean_fingertip_error_mm,fingertip_detection_accuracy\n";
  for (const MethodEvaluation& m : run.methods)
    for (const SequenceSummary& s : m.per_sequence)
      ps += fmt::format("{},{},{},{},{},{}\n", field(m.name), field(s.name), s.frame_count,
                        s.frame_mean_error.count ? number(s.frame_mean_error.mean_mm) : "",
                        s.frame_fingertip_error.count ? number(s.frame_fingertip_error.mean_mm) : "",
                        s.fingertip_detection ? number(s.fingertip_detection->accuracy()) : "");
  put("per_sequence.csv", ps);

  for (const MethodEvaluation& m : run.methods) {
    std::string pf = "frame_index,frame_id,sequence,mean_error_mm,max_error_mm,cumulative_mean_error_mm\n";
    for (std::size_t f = 0; f < m.frame_mean_error_mm.size(); ++f)
      pf += fmt::format("{},{},{},{},{},{}\n", m.frames.begin + f, field(m.frame_ids[f]), field(m.sequences[f]),
                        number(m.frame_mean_error_mm[f]), number(m.frame_max_error_mm[f]),
                        number(m.cumulative_mean_error_mm[f]));
    put(fmt::format("per_frame_error_{}.csv", file_name_part(m.name)), pf);
  }
  return written;
}

}  // namespace hf::eval
