#pragma once
// Every setting of the Residual Error Regressor (guided-optimisation paper §6), units in their
// names, read from a TOML file of three tables (defaults: train/configs/rer_default.toml):
//
//   [features]      features_per_joint f (paper 500), radius_mm (paper 20), seed of the offsets
//   [cascade]       tiers K (paper 2), step_fraction (the fractional step, 0.5), variance_kept
//                   (PCA, 0.95), ridge_lambda, pca_max_samples (samples the PCA basis is fitted on)
//   [perturbation]  the distribution of the tracker's perturbed initial states and CDO's run to
//                   convergence: perturbations_per_frame, translation_sd_mm, rotation_sd_deg,
//                   articulation_sd_deg, convergence_max_frames, convergence_tolerance_mm, seed,
//                   tracked_samples (also the states CDO reaches tracking the packs' sequences)
//
// An unknown key, a wrong type or a value out of range is an error naming the file and the setting.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::rer {

struct FeatureSettings {
  int features_per_joint = 500;  // f: depth differences read around each joint (Eq. 7)
  double radius_mm = 20;         // offsets uniform in a disc of this radius, metric (normalised by the joint's depth)
  std::uint64_t seed = 0;        // the offsets' random stream
};

struct CascadeSettings {
  int tiers = 2;                  // K (Eq. 8–9)
  double step_fraction = 0.5;     // each tier applies this fraction of its predicted update
  double variance_kept = 0.95;    // PCA keeps the fewest components explaining this fraction of the variance
  double ridge_lambda = 1000;     // ridge penalty on R^k, in units of the projected features squared
  int pca_max_samples = 2000;     // the basis is fitted on at most this many samples (evenly spaced)
};

// The tracker's initial state, perturbed (pose space of hand::HandPose), then CDO run on the frame
// until the joints move less than convergence_tolerance_mm in one frame of simulation, at most
// convergence_max_frames frames. Perturbation 0 of each frame is the unperturbed initial state.
struct PerturbationSettings {
  int perturbations_per_frame = 4;
  double translation_sd_mm = 10;    // per axis, Gaussian
  double rotation_sd_deg = 10;      // per axis of the global rotation's axis-angle, Gaussian
  double articulation_sd_deg = 10;  // per articulation angle, Gaussian, then clamped to the limits
  int convergence_max_frames = 5;
  double convergence_tolerance_mm = 0.5;
  std::uint64_t seed = 0;
  // 1: besides the perturbed samples, one sample per training frame of the state CDO reaches when it
  // tracks the packs' frames in order, its state carried within a sequence and reset where the
  // sequence name changes (what hf-predict applies the cascade to). 0: perturbed samples only.
  // Absent from models written before it (read as 0).
  int tracked_samples = 0;
};

struct RerSettings {
  FeatureSettings features;
  CascadeSettings cascade;
  PerturbationSettings perturbation;

  // Throws hf::core::Error naming `who` and the setting.
  void check(const std::string& who) const;
  nlohmann::json to_json() const;
  // The defaults overridden by the file's keys.
  static RerSettings from_toml_file(const std::filesystem::path& path);
  // A to_json() object (what a model file stores), every key required; throws naming `who`.
  static RerSettings from_json(const nlohmann::json& j, const std::string& who);
};

}  // namespace hf::rer
