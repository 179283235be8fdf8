#pragma once
// Dataset settings from a TOML file (the config file of `hf-data`; flags override it). Keys:
//   dataset, root, split, subset, sequences = [..], labels_only, camera = "<preset>"
//   [camera_intrinsics] fx_px, fy_px, cx_px, cy_px, width_px, height_px, y_up
//   [icvl]    skip_malformed_lines
//   [nyu]     kinect, joint_set ("nyu" | "nyu14"), joint_source ("xyz" | "uvd"), max_label_disagreement_mm
//   [cvar]    fold, fold_count
//   [dexter1] mirror_x, background_mm
//   [image_sequence] name, depth_pattern, labels_pattern, labels_required, depth_scale_mm,
//             invalid_raw = [..], max_valid_mm, joints_file, joint_layout, joints_uvd,
//             label_colours = [[r, g, b, part], ..], unmapped_colour_part
// An unknown key or a value of the wrong type is an hf::core::Error naming the file and the key.
#include "datasets/dataset_registry.hpp"

#include <filesystem>
#include <string>

namespace hf::datasets {

struct DatasetConfig {
  std::string dataset;
  std::filesystem::path root;
  DatasetOptions options;
};

DatasetConfig read_dataset_config(const std::filesystem::path& path);
DatasetConfig parse_dataset_config(std::string_view toml_text, const std::string& file_name);

}  // namespace hf::datasets
