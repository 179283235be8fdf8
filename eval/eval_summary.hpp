#pragma once
// summary.json and the terminal table: the same figures, for every method. JSON keys explain
// themselves (units in the names); curves are lists of [threshold_mm, fraction].
#include "datasets/core/provenance.hpp"
#include "eval/eval_run.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace hf::eval {

nlohmann::json method_summary_json(const MethodEvaluation& m);
nlohmann::json summary_json(const EvalRun& run, const core::Provenance& provenance);

// A fixed-width table: one row per method (frames, mean/median/std error, worst-case success at 20
// and 40 mm, area under the worst-case curve, failures), then per-sequence rows.
std::string summary_table(const nlohmann::json& summary);

}  // namespace hf::eval
