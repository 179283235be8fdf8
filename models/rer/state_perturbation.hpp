#pragma once
// The perturbed initial states the RER is trained from (guided-optimisation paper §6): not noise on
// the ground truth, but the tracker's own initial state moved at random, so that the residuals CDO
// leaves after converging from it are the tracker's own failure modes. In pose space
// (hand::HandPose): the wrist translated by N(0, translation_sd_mm²) per axis, the hand rotated
// about the wrist by an axis-angle of N(0, rotation_sd_deg²) per axis, each articulation angle
// moved by N(0, articulation_sd_deg²) and clamped into its limits. Perturbation 0 is the state
// itself. Draws from the stream (seed, frame, kPerturbationPurpose, perturbation): never the thread.
#include "models/hand/hand_pose.hpp"
#include "models/hand/joint_limits.hpp"
#include "models/rer/rer_settings.hpp"

#include <cstdint>

namespace hf::rer {

hand::HandPose perturb_pose(const hand::HandPose& pose, const PerturbationSettings& settings, const hand::JointLimits& limits,
                            std::uint64_t frame_index, int perturbation);

}  // namespace hf::rer
