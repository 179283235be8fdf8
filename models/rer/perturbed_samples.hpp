#pragma once
// The RER's training samples (guided-optimisation paper §6): for each training frame with a hand and
// a complete ground truth, perturbations_per_frame perturbed copies of the tracker's initial state
// (state_perturbation.hpp; the initial state is the tracker's own re-initialisation from the forest's
// labels, cdo::CdoTracker::initial_pose), each run through CDO on that frame's labelled cloud until
// the joints move less than convergence_tolerance_mm in one frame of simulation (at most
// convergence_max_frames frames, the tracker's lost-track re-initialisation included). A sample is
// (frame, the converged 21 joints H⁰, the ground truth H*). OpenMP over frames, one tracker per
// thread; sample i of frame f is written at its own slot, so the samples do not depend on threads.
// With settings.tracked_samples, one more sample per frame follows them all: the joints CDO gives
// when it tracks the frames in order (one tracker, one thread, reset where the sequence name
// changes), the state hf-predict applies the cascade to on sequences.
#include "datasets/frame.hpp"
#include "models/cdo/cdo_tracker.hpp"
#include "models/rer/rer_settings.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

namespace hf::rer {

inline constexpr int kStateSize = 3 * 21;  // the canonical 21 joints, xyz mm, joint-major

struct PerturbedSamples {
  std::vector<std::size_t> frame;  // per sample, the index in the frame source
  Eigen::MatrixXd start;           // kStateSize × N: CDO's converged joints
  Eigen::MatrixXd truth;           // kStateSize × N
  std::size_t frames = 0, frames_without_hand = 0, frames_without_truth = 0;
  std::size_t simulated_frames = 0, reinitialisations = 0;  // CDO frames run, and its re-initialisations among them
  std::size_t tracked = 0;  // samples from tracking the sequences (the last columns)
};

struct TrackerParts {
  std::shared_ptr<const hand::HandKinematics> kinematics;
  std::shared_ptr<const forest::HandPartForest> forest;
  cdo::CdoSettings settings;
};

// Throws hf::core::Error when no frame gives a sample.
PerturbedSamples make_perturbed_samples(const datasets::FrameSource& data, const TrackerParts& tracker, const PerturbationSettings& settings);

// The state vector of 21 canonical joints (all must be valid) and back.
Eigen::VectorXd joints_to_state(const datasets::JointPositions& joints);
Eigen::Matrix3Xd state_to_joints(const Eigen::VectorXd& state);

}  // namespace hf::rer
