#pragma once
// `hf-predict bench-cdo`: the CDO tracker against the pixel forest's mean-shift joints on the same
// frames, single thread: each CDO stage timed apart by the thread's CPU time (segmentation, voxel
// filter = back-projection + VoxelGrid, forest on the voxel points, solver with its re-initialisation),
// the peer timed whole (forest on max_points random hand pixels of the same segmentation, per-part mean
// shift, part-to-joint regressor), and the mean joint error of both against the frames' ground truth.
// Frames are taken in pack order as sequences (the tracker's state is reset at each new sequence), or
// each frame on its own (`independent_frames`: the state is reset before every frame, for packs of
// unrelated poses such as hf-label synth's). With `pack_labels` the points take the pack's own part
// labels instead of the forest's (a diagnostic: the solver apart from the forest's mistakes).
// Untimed, the error of the initialisation alone (cdo::CdoTracker::initial_pose) on the same frames.
// With `true_pose_check` (one pack with /pose, e.g. hf-label synth's) the model is checked against
// the rendered hand: the bodies at the frame's true pose, their joints' error (the body model's own
// offset from the ground truth), the mean signed depth of the pack-labelled points behind each
// body's camera-facing surface along the view ray (positive: the skin lies behind the capsule, the
// capsule is too thick or too near), and the error after one frame simulated from the true pose at
// rest on the pack-labelled points (how far the simulation drifts from the truth by itself).
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::predict {

// Prints the table and returns the figures as JSON with provenance.
nlohmann::json run_cdo_bench_report(const std::filesystem::path& tracker_model, const std::vector<std::filesystem::path>& packs,
                                    std::size_t max_frames, bool independent_frames, bool pack_labels,
                                    bool true_pose_check = false);

}  // namespace hf::predict
