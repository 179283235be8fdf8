#pragma once
// The qualitative view of an evaluation: each method's worst frames (eval/worst_frames.hpp) drawn
// with their ground truth and prediction (eval/frame_overlay.hpp) into DIR/worst_frames/.
#include "eval/eval_run.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace hf::eval {

// Writes DIR/worst_frames/<method>_<rank>.png for the `count` worst frames of every method and
// returns, per method name, {"frames": [{rank, frame, frame_id, sequence, max_error_mm,
// mean_error_mm, worst_joint, image}], "frames_with_failed_joints", "depth"}: where the depth came
// from, or why there is none.
nlohmann::json write_worst_frame_figures(const EvalRun& run, const std::filesystem::path& dir, std::size_t count);

}  // namespace hf::eval
