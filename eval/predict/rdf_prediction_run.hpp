#pragma once
// `hf-predict` for the hand-part forest as a library call: label every frame's hand pixels (or a
// subset), score them against the pack's part labels when present, turn labels into joints by
// per-part mean shift and the model's part-to-joint regressor, and write
//   - handforge HDF5 predictions (eval/prediction_file.hpp) in the data's joint layout,
//   - optionally the same joints as community-format text (one frame per line, J x (u, v, d)),
//   - optionally the per-pixel labels as a dataset pack (depth, predicted parts, predicted joints).
#include "datasets/hand_parts.hpp"
#include "eval/confusion_matrix.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/part_mean_shift.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hf::eval {

struct RdfPredictionJob {
  std::filesystem::path model;
  std::vector<std::filesystem::path> data;
  std::filesystem::path out;          // HDF5 predictions (required)
  std::filesystem::path text_out;     // community text ("" = none)
  std::filesystem::path labels_out;   // label pack ("" = none)
  forest::LabellingSettings labelling;
  bool segment_like_training = true;  // use the model's pixels.segment_radius_mm
  // The posterior filter: each unset value is the model's inference.posterior_filter_*.
  std::optional<double> filter_radius_mm, filter_depth_gate_mm;
  forest::MeanShiftSettings mean_shift;
};

struct RdfPredictionSummary {
  std::size_t frames = 0, classified_pixels = 0;
  bool scored = false;  // the data carried part labels
  eval::ConfusionMatrix confusion{kLabelledPartCount};         // the labels written (after the posterior filter)
  eval::ConfusionMatrix forest_confusion{kLabelledPartCount};  // Eq. (5) on Eq. (4), before the filter
  forest::PosteriorFilter filter;                // as applied
  double seconds = 0;
  std::string joint_layout;
  nlohmann::json to_json() const;
  std::string table() const;
};

RdfPredictionSummary run_rdf_prediction(const RdfPredictionJob& job);

}  // namespace hf::eval
