#pragma once
// `hf-predict bench-retrieval`: the hierarchical search's stages on the same frames, single thread
// (the thread's CPU time of each query, segmentation to pose): kd-tree alone, + chamfer re-ranking,
// + clustering and temporal blending, + large-database refinement, and the refinement as it was
// before (OpenCV's distance transform of every sample, the strongest peer of the fast transform);
// each stage's mean joint error against the frames' ground truth (canonical joints), its queries per
// second and its speed over the stage before; the distance transforms alone (µs each, ours and
// OpenCV's, on the database's own edge images); every frame's error per stage (for the per-frame
// plot); the load average at the start and the end. Frames in pack order as sequences (the
// tracker's state reset at each new sequence and when the hand leaves), as hf-predict runs them.
#include "models/retrieval/retrieval_search.hpp"

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::predict {

// Prints the table and returns the figures as JSON with provenance; `settings` are the search's
// (its stage ignored: every stage runs).
nlohmann::json run_retrieval_bench_report(const std::filesystem::path& model, const std::vector<std::filesystem::path>& packs,
                                          std::size_t max_frames, const retrieval::SearchSettings& settings);

}  // namespace hf::predict
