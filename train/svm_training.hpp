#pragma once
// Training the false-positive rejection SVR (stage 3) end to end: hand and non-hand blobs from
// annotated CVAR folders and from synthetic hands and distractors, an EPS_SVR with an RBF kernel,
// saved as a model file with its provenance (`hf-train svm`).
#include "models/fingertip/blob_classifier.hpp"
#include "models/fingertip/fingertip_settings.hpp"

#include <array>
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
  std::size_t held_object_scenes = 400;   // make_held_object_scene: half with the user's hand beside the object
  bool mine_all_blobs = true;             // real negatives: every bottom-edge cluster (mining_settings), not only kept ones
  bool balance = true;                    // repeat the smaller class to the larger's count (balance_classes)
  bool cross_validate = true;             // leave one training folder out (needs two folders or more)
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
  // Leave-one-folder-out on the training folders: trained on the other folders and all synthetic
  // blobs (balanced as the final model), scored on the held-out folder's blobs at the threshold.
  struct Fold {
    std::string held_out;
    std::size_t hand = 0, hand_passed = 0, non_hand = 0, non_hand_passed = 0;
    double precision() const { return hand_passed + non_hand_passed ? double(hand_passed) / double(hand_passed + non_hand_passed) : 1.0; }
    double recall() const { return hand ? double(hand_passed) / double(hand) : 1.0; }
    // Recall and the non-hand pass count at other thresholds (kFoldThresholds), for the threshold's choice.
    std::vector<std::size_t> hand_passed_at, non_hand_passed_at;
  };
  static constexpr std::array<double, 5> kFoldThresholds{0.1, 0.2, 0.3, 0.4, 0.5};
  std::vector<Fold> folds;
  std::size_t balancing_repeats = 0;
  std::size_t hand_samples = 0, non_hand_samples = 0;
  double training_set_agreement = 0;  // sanity figure on the training blobs, not a held-out score
  nlohmann::json provenance;
  std::string table() const;
  nlohmann::json to_json() const;
};

SvmTrainingSummary run_svm_training(const SvmTrainingJob& job);

}  // namespace hf::train
