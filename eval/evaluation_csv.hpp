#pragma once
// CSV files of every curve and per-frame error, for spreadsheets and other plotting tools:
//   max_error_success.csv, mean_error_success.csv, joint_success.csv: threshold_mm, one column per method
//   per_joint_mean_error.csv: joint, one column per method (mm), last row "mean" (over frames)
//   per_sequence.csv: method, sequence, frames, mean_error_mm, mean_fingertip_error_mm, fingertip accuracy
//   per_frame_error_<method>.csv: frame_index, frame_id, sequence, mean_error_mm, max_error_mm,
//     cumulative_mean_error_mm (failed frames: "inf"; frames without ground truth: empty)
#include "eval/eval_run.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hf::eval {

// A method name as a file-name part: letters, digits, '.', '-' and '_' kept, anything else '_'.
std::string file_name_part(const std::string& method_name);

// Writes the files above into `dir` (atomically, each); returns their paths.
std::vector<std::filesystem::path> write_evaluation_csv(const EvalRun& run, const std::filesystem::path& dir);

}  // namespace hf::eval
