#pragma once
// One self-contained HTML page of an evaluation folder: the summary table, the per-sequence table,
// the provenance, and every figure embedded as a base64 PNG (no external files, no scripts), built
// from DIR/summary.json and the PNGs beside it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::eval {

// The page for `summary`, with figures read from `dir` (figures that are absent are skipped).
std::string html_report(const nlohmann::json& summary, const std::filesystem::path& dir);

// Reads DIR/summary.json and writes DIR/report.html atomically; returns its path. Throws hf::core::Error
// naming the file when summary.json is missing or not an hf-eval summary.
std::filesystem::path write_html_report(const std::filesystem::path& dir);

}  // namespace hf::eval
