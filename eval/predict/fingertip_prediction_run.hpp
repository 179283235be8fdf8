#pragma once
// hf-predict --method fingertips: the AR-glasses hand model estimator (models/fingertip/) over any
// dataset, written as HDF5 predictions hf-eval scores like every other method. Its fingertips carry
// no finger identity, so they fill the layout's five tip slots in detection order and the file is
// marked fingertips_unordered (hf-eval then matches them one-to-one, Hungarian). The wrist joint,
// where the layout has one, is the midpoint of the two wrist points.
#include "datasets/dataset_registry.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::eval {

struct FingertipPredictionJob {
  std::string dataset = "cvar";            // open_dataset() name ("pack" for an HDF5 pack)
  std::filesystem::path root;              // dataset root (or the pack file)
  DatasetOptions options;
  std::filesystem::path settings_toml;     // estimator settings ([planes], [blobs], ...); empty = defaults
  std::filesystem::path classifier_model;  // blob SVR from hf-train svm; empty = no rejection
  bool tracked = true;                     // hold occluded tips at their last position (reset per sequence)
  std::filesystem::path out;               // HDF5 predictions
  std::filesystem::path text_out;          // optional community-format text (J x u v d; missing = nan)
  std::filesystem::path keypoints_out;     // optional JSON: every frame's 8-keypoint hand model
};

struct FingertipPredictionSummary {
  std::size_t frames = 0, hands_found = 0, fingertips_detected = 0;
  double seconds = 0;
  nlohmann::json config;
  std::string table() const;
  nlohmann::json to_json() const;
};

FingertipPredictionSummary run_fingertip_prediction(const FingertipPredictionJob& job);

}  // namespace hf::eval
