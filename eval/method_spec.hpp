#pragma once
// One method to evaluate: a name, its prediction file and, when the file covers only part of the
// ground truth, the ground-truth frames it covers. On the command line: NAME=FILE or
// NAME=FILE@BEGIN:END (e.g. DeepPrior=CVWW15_ICVL_Prior.txt@0:702).
#include "datasets/camera.hpp"
#include "datasets/pose_set.hpp"
#include "eval/frame_range.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace hf::eval {

struct MethodSpec {
  std::string name;
  std::filesystem::path file;
  std::optional<FrameRangeSpec> frames;  // unset: the run's frames (all, or --frames)
  // Joint set of a community-format file when it differs from the dataset's (e.g. "canonical"
  // for a 21-joint prediction on ICVL); HDF5 predictions name their own.
  std::string joint_set;
  // What a text file's numbers are: "" (uvd, refused when too many joints fall outside the image, see
  // kMaxUvdOutsideFraction), "uvd" (taken as given) or "xyz" (camera-frame mm). HDF5 files say it themselves.
  std::string text_format;
};

// A text file read as uvd by default is refused when more than this fraction of its joints fall outside
// the image: the sign of xyz in mm read as pixels (datasets/community_format.hpp).
inline constexpr double kMaxUvdOutsideFraction = 0.25;

// Throws hf::core::Error quoting `text` when it is not NAME=FILE[@BEGIN:END].
MethodSpec parse_method_spec(std::string_view text);

// Reads the prediction file (community text lifted through `camera`, or handforge HDF5) in its
// own joint set, then maps it to `target_joint_set`.
datasets::PoseSet load_method_predictions(const MethodSpec& spec, const datasets::Camera& camera, const std::string& default_joint_set,
                                const std::string& target_joint_set);

}  // namespace hf::eval
