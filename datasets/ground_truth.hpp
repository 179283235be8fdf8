#pragma once
// Ground truth of a dataset as one PoseSet, from community-format label files or from any
// FrameSource:
//   - a file: community-format labels in the dataset's label joint set (dataset_registry.hpp; one
//     per path, joined in the order given); a file starting with the HDF5 signature is opened as a
//     dataset pack;
//   - a folder: the dataset's loader (open_dataset), labels only.
#include "datasets/camera.hpp"
#include "datasets/frame.hpp"
#include "datasets/pose_set.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hf::datasets {

struct GroundTruthSpec {
  std::string dataset;                       // a dataset with a label joint set (dataset_registry.hpp)
  std::vector<std::filesystem::path> paths;  // files or folders, joined in order
  std::string split;  // for a dataset root; "" keeps the loader's default (ICVL/NYU test, CVAR all)
};

struct GroundTruth {
  PoseSet poses;  // in the dataset's label joint set
  Camera camera;
  std::vector<std::string> sources;  // the label files or loaders read, in order
  std::vector<std::string> notes;    // the loaders' notes, one line each
  std::vector<std::size_t> part_frame_counts;  // frames of each path of the spec, in order
};

// Throws hf::core::Error for an unknown dataset, one without a label joint set, a missing path and
// whatever the loader or the label file reader reports.
GroundTruth load_ground_truth(const GroundTruthSpec& spec);

// The depth image of frame `index` (counted over the spec's paths in order, as `gt` holds them),
// for people to look at beside its joints: read from a dataset pack or a dataset root with its
// images; nullopt for a community-format label file, which has no depth. Throws what the loader
// throws for a frame it cannot read.
std::optional<DepthImage> ground_truth_depth(const GroundTruthSpec& spec, const GroundTruth& gt, std::size_t index);

// Every frame's joints of a source (no depth kept), mapped to `joint_set` when the source's
// layout differs (NYU's 36 -> the 14 evaluation joints by selection; others through canonical).
PoseSet pose_set_from_frames(const FrameSource& source, const std::string& joint_set);

// The mapping that brings poses of joint set `from` to `to`: identity, NYU 36 -> 14 by selection,
// else through the canonical skeleton (datasets/benchmark_layouts.hpp).
PoseSet to_joint_set(const PoseSet& poses, const std::string& to);

}  // namespace hf::datasets
