#pragma once
// Ground truth for hf-eval, from community-format label files or from any FrameSource.
//   - a file: read as community-format labels of the preset's joint set (one per --gt, joined in
//     the order given); a file starting with the HDF5 signature is opened as a dataset pack;
//   - a folder: the dataset's loader (frame_source_registry.hpp), labels only; for a preset without
//     a loader, the preset's test label files under it.
#include "datasets/camera.hpp"
#include "datasets/core/progress.hpp"
#include "datasets/frame.hpp"
#include "eval/benchmark_preset.hpp"
#include "eval/pose_set.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hf::eval {

struct GroundTruthSpec {
  std::string dataset;                       // preset name (benchmark_preset.hpp)
  std::vector<std::filesystem::path> paths;  // files or folders, joined in order
  std::string split;  // for a dataset root; "" keeps the loader's default (ICVL/NYU test, CVAR all)
};

struct GroundTruth {
  PoseSet poses;  // in the preset's joint set
  Camera camera;
  std::vector<std::string> sources;  // the label files or loaders read, in order
  std::vector<std::string> notes;    // the loaders' notes, one line each
};

GroundTruth load_ground_truth(const GroundTruthSpec& spec);

// Every frame's joints of a source (no depth kept), mapped to `joint_set` when the source's
// layout differs (NYU's 36 -> the 14 evaluation joints by selection; others through canonical).
PoseSet pose_set_from_frames(const FrameSource& source, const std::string& joint_set);

// The mapping that brings poses of joint set `from` to `to`: identity, NYU 36 -> 14 by selection,
// else through the canonical skeleton (datasets/benchmark_layouts.hpp).
PoseSet to_joint_set(const PoseSet& poses, const std::string& to);

}  // namespace hf::eval
