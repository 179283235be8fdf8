#pragma once
// `hf-train rer` as a library call (guided-optimisation paper §6): the Residual Error Regressor of a
// CDO tracker, in order:
//   1. the tracker (its file, its forest, the bundled hand) and the training frames;
//   2. the training samples: each frame's perturbed tracker states run through CDO to convergence
//      (models/rer/perturbed_samples.hpp);
//   3. the feature offsets (models/rer/depth_features.hpp, Eq. 7), D = the tracker's θ_h;
//   4. the cascade: per tier, PCA of the features at the current states, ridge regression of the
//      residual, the fractional step (models/rer/cascade.hpp, Eq. 8–9);
//   5. the model file (models/rer/rer_model_file.hpp) with the tracker's and forest's fingerprints.
#include "models/rer/rer_model_file.hpp"
#include "models/rer/rer_settings.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::train {

struct RerTrainingJob {
  std::vector<std::filesystem::path> data;
  std::filesystem::path tracker_model, out;
  rer::RerSettings settings;
  std::string config_file;  // the TOML the settings came from ("" = defaults), for provenance
  bool keep_pca_basis = false;  // write format version 1 (PCA basis and ridge map) instead of the folded tiers
};

struct RerTrainingSummary {
  nlohmann::json report;  // samples, per-tier components, kept variance and residuals, seconds
  std::string table() const;
};

// Throws hf::core::Error naming the file for a tracker that is not a CDO tracker file, packs whose
// frames give no sample, and settings out of range.
RerTrainingSummary run_rer_training(const RerTrainingJob& job);

}  // namespace hf::train
