#pragma once
// Training the false-positive rejection SVR (stage 3) end to end: hand and non-hand blobs from
// annotated CVAR folders and from synthetic hands and distractors, an EPS_SVR with an RBF kernel,
// saved as a model file with its provenance (`hf-train svm`).
#include "models/fingertip/blob_classifier.hpp"
#include "models/fingertip/fingertip_settings.hpp"

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::train {

struct SvmTrainingJob {
  fingertip::EstimatorSettings settings;  // the estimator whose blobs are classified
  std::filesystem::path cvar_root;        // CVAR root; empty = synthetic blobs only
  std::vector<std::string> folders;       // CVAR folders to take annotated blobs from (e.g. P1, P3)
  std::size_t synthetic_hands = 300, synthetic_distractors = 300;
  fingertip::SvrParameters svr;
  std::uint64_t seed = 1;
  std::filesystem::path out;              // model file
  std::string tool = "hf-train svm";      // recorded in the provenance
  nlohmann::json extra_config = nlohmann::json::object();  // e.g. the settings file's path
};

struct SvmTrainingSummary {
  struct Source {
    std::string name;
    std::size_t frames = 0, hand_blobs = 0, non_hand_blobs = 0, frames_without_blob = 0;
  };
  std::vector<Source> sources;
  std::size_t hand_samples = 0, non_hand_samples = 0;
  double training_set_agreement = 0;  // sanity figure on the training blobs, not a held-out score
  nlohmann::json provenance;
  std::string table() const;
  nlohmann::json to_json() const;
};

SvmTrainingSummary run_svm_training(const SvmTrainingJob& job);

}  // namespace hf::train
