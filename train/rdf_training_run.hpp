#pragma once
// `hf-train rdf` as a library call: read the packs, sample pixels, grow the forest, write the
// model file with its provenance and training-data identity, and report the figures.
#include "datasets/core/progress.hpp"
#include "models/forest/hand_parts/hand_part_forest_trainer.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::train {

struct RdfTrainingJob {
  std::vector<std::filesystem::path> data;
  std::filesystem::path out;
  forest::RdfSettings settings;
  std::string config_file;  // the TOML the settings came from ("" = defaults), for provenance
};

struct RdfTrainingSummary {
  forest::RdfTrainingReport report;
  std::vector<std::vector<forest::LevelMetrics>> levels;
  std::vector<std::size_t> split_nodes, leaves;
  double load_seconds = 0, train_seconds = 0;
  std::uintmax_t model_file_bytes = 0;
  nlohmann::json training_data;
  nlohmann::json to_json() const;  // self-explaining keys
  std::string table() const;       // the human report
};

RdfTrainingSummary run_rdf_training(const RdfTrainingJob& job);

}  // namespace hf::train
