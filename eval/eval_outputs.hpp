#pragma once
// Everything an hf-eval run writes into its output folder: summary.json (with provenance), the
// CSV files (evaluation_csv.hpp), the figures (gnuplot_plots.hpp, when config.plots) and
// report.html (html_report.hpp, when config.html).
#include "datasets/core/provenance.hpp"
#include "eval/eval_run.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::eval {

struct EvalOutputs {
  nlohmann::json summary;
  std::vector<std::filesystem::path> files;
};

// Creates `dir` when needed. Throws hf::core::Error when a file cannot be written or gnuplot fails.
EvalOutputs write_evaluation_outputs(const EvalRun& run, const core::Provenance& provenance, const std::filesystem::path& dir);

}  // namespace hf::eval
