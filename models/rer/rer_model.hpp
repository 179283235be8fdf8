#pragma once
// A trained Residual Error Regressor (guided-optimisation paper §6) and its application to a
// tracker's estimate: tier by tier, the features (Eq. 7) read at the current joints, the tier's
// update ΔH^k = R^k P^kᵀ (x − μ^k) + b^k (Eq. 8–9), of which step_fraction is applied; the
// features are re-read at the updated joints for the next tier.
#include "datasets/camera.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/frame.hpp"
#include "models/rer/cascade.hpp"
#include "models/rer/rer_settings.hpp"

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::rer {

// The tracker the cascade was trained with: its file, and its and its forest's content fingerprints.
struct TrackerIdentity {
  std::filesystem::path tracker_model;
  std::string tracker_fnv1a, forest_fnv1a;
};

struct RerModel {
  RerSettings settings;
  double depth_range_mm = 0;        // D of Eq. 7: the tracker's θ_h
  Eigen::Matrix2Xf offsets_mm;      // 2 × (21 f), joint-major (depth_features.hpp)
  std::vector<Tier> tiers;          // settings.cascade.tiers of them, folded
  TrackerIdentity tracker;
  datasets::Camera training_camera;
  core::Provenance provenance;
  nlohmann::json training_data = nlohmann::json::object();
  nlohmann::json training_report = nlohmann::json::object();
};

// The first `tiers` tiers (all when negative) applied to `joints` (canonical 21, camera frame). An
// estimate with an invalid or non-finite joint is returned unchanged.
datasets::JointPositions refine_joints(const RerModel& model, const datasets::Frame& frame, const datasets::JointPositions& joints,
                                       int tiers = -1);

}  // namespace hf::rer
