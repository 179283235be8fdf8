#include "eval/eval_outputs.hpp"

#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "eval/eval_summary.hpp"
#include "eval/evaluation_csv.hpp"
#include "eval/gnuplot_plots.hpp"
#include "eval/html_report.hpp"
#include "eval/worst_frame_figures.hpp"

#include <fmt/format.h>

namespace hf::eval {

namespace fs = std::filesystem;

EvalOutputs write_evaluation_outputs(const EvalRun& run, const core::Provenance& provenance, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw core::Error(fmt::format("{}: cannot create the output folder ({})", dir.string(), ec.message()));
  EvalOutputs out;
  out.summary = summary_json(run, provenance);
  if (run.config.worst_frames > 0 && (run.config.plots || run.config.html)) {
    const nlohmann::json worst = write_worst_frame_figures(run, dir, static_cast<std::size_t>(run.config.worst_frames));
    for (const auto& [name, w] : worst.items()) {
      out.summary["methods"][name]["worst_frames"] = w;
      for (const auto& f : w["frames"]) out.files.push_back(dir / f["image"].get<std::string>());
    }
  }
  core::write_file_atomically(dir / "summary.json", out.summary.dump(2) + "\n");
  out.files.push_back(dir / "summary.json");
  for (const fs::path& p : write_evaluation_csv(run, dir)) out.files.push_back(p);
  if (run.config.plots)
    for (const fs::path& p : write_plots(run, dir)) out.files.push_back(p);
  if (run.config.html) out.files.push_back(write_html_report(dir));
  return out;
}

}  // namespace hf::eval
