#pragma once
// The hand-part pixel forest as a runtime file (docs/runtime_format.md, model kind 1): the settings
// hf-predict labels with, the trees' node records, the sparse leaf rows and the part-to-joint
// regressor, laid out for the reader's walk. Order of the export: load the model file, resolve the
// effective labelling settings (the model's, then the flags, as hf-predict resolves them), read the
// training camera, lay out the sections, assemble, write atomically.
#include "datasets/camera.hpp"
#include "datasets/core/provenance.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/hand_part_forest.hpp"
#include "models/forest/hand_parts/part_mean_shift.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace hf::runtime {

// hf-predict's flags for this family that change what it predicts; unset = the model's setting.
struct ForestExportSettings {
  std::optional<double> segment_radius_mm, filter_radius_mm, filter_depth_gate_mm;
  forest::MeanShiftSettings mean_shift;
};

// The labelling hf-predict runs `forest` with under these flags (every hand pixel: no subset).
forest::LabellingSettings effective_labelling(const forest::HandPartForest& forest, const ForestExportSettings& settings);

// The runtime file's bytes. Same arguments, same bytes.
std::string hand_part_forest_runtime_bytes(const forest::HandPartForest& forest, const forest::LabellingSettings& labelling,
                                           const forest::MeanShiftSettings& mean_shift,
                                           const std::optional<datasets::Camera>& training_camera,
                                           const std::string& provenance_json);

// hf-export on a hand-part model file: writes `out` atomically, with `provenance` (the export's
// own: tool, version, revision, flags) beside the model's. Throws hf::core::Error when `out` is the
// model file itself or the model cannot be read.
void export_hand_part_forest(const std::filesystem::path& model, const std::filesystem::path& out,
                             const ForestExportSettings& settings, const core::Provenance& provenance);

}  // namespace hf::runtime
