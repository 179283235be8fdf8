#pragma once
// What hf-predict reports about a run: frames, time, the predictor's per-frame figures summed, and
// for a family that labels pixels the per-pixel scores against the data's part labels (the labels
// written and, when the family filters them, the labels before its filter).
#include "eval/confusion_matrix.hpp"
#include "models/segmentation/hand_region.hpp"

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::predict {

struct PredictionSummary {
  std::string method, joint_layout;
  std::size_t frames = 0;
  double seconds = 0;
  nlohmann::json config;                          // the provenance config of the outputs
  std::map<std::string, std::uint64_t> figures;   // FramePrediction::figures, summed over frames
  int part_classes = 0;                           // Predictor::part_class_count(); 0 = no pixels labelled
  std::uint64_t classified_pixels = 0;
  bool scored = false;                            // some frame carried part labels
  bool filtered = false;                          // the family reported labels before a filter
  eval::ConfusionMatrix confusion{0}, before_filter{0};  // both of part_classes classes
  segmentation::RegionScore segmentation;         // the hand pixels taken against the data's, scored frames

  // {method, frames, seconds, frames_per_second, joint_layout, config, <each figure>, and with part
  //  labels classified_pixels, scored_against_pack_labels, segmentation, per_pixel, per_pixel_before_filter}
  nlohmann::json to_json() const;
  std::string table() const;
};

}  // namespace hf::predict
