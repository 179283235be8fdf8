#pragma once
// `hf-predict bench-rer`: CDO + the Residual Error Regressor against CDO alone on the same frames,
// single thread (the thread's CPU time): the tracker's frame timed whole, then each RER tier (feature
// reading and the tier's affine map) timed apart; the mean joint error of CDO alone and after each
// tier against the frames' ground truth, the frames the RER makes worse (mean joint error of the
// frame above CDO's), per-joint errors, and every scored frame's error with its pack index and where
// each sequence starts (for per-frame and cumulative plots, models/rer/docs/).
// Frames are taken in pack order as sequences (the tracker's state reset at each new sequence), or
// each on its own (`independent_frames`, for packs of unrelated poses such as hf-label synth's).
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::predict {

// Prints the table and returns the figures as JSON with provenance.
nlohmann::json run_rer_bench_report(const std::filesystem::path& rer_model, const std::vector<std::filesystem::path>& packs,
                                    std::size_t max_frames, bool independent_frames);

}  // namespace hf::predict
