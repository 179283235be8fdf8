#pragma once
// Synthetic sequences: smooth pose trajectories for trackers, temporal priors and recovery tests.
//
// A synthetic set of N frames with sequence.frames_per_sequence = F > 0 is cut into sequences of F
// frames (the last may be shorter); frame i is frame t = i mod F of sequence s = i div F, named
// "synth-<s>" in the pack's /sequence and "synth-<s>/<t>" in its /frame_id.
//
// Keyframes every K = keyframe_interval frames. Keyframe 0 of a sequence is a pose of the sampler
// (pose_sampler.hpp); keyframe j + 1 moves from keyframe j towards a fresh sample by keyframe_step
// (a random walk that stays in the sampler's distribution's span: 1 = independent keyframes). Between
// keyframes j and j + 1 the pose is interpolated with the eased fraction e = 3f² − 2f³ (velocity zero
// at keyframes): wrist position and articulation angles linearly, the global rotation by slerp. The
// hand's shape (global scale, bone lengths) is keyframe 0's for the whole sequence: one hand per
// sequence.
//
// Leaving the view (exit_probability per sequence): the hand slides sideways out of the image over
// exit_transition_frames, stays out for exit_frames (no hand pixel is rendered; the joints keep their
// true, out-of-view positions), and slides back over exit_transition_frames; the articulation and
// rotation go on evolving meanwhile, so the pose it returns with is not the one it left with. A frame
// is "out of view" exactly when it has no pixel of a hand part (datasets/hand_parts.hpp 0-15).
//
// Randomness: keyframe j of sequence s from its own stream (seed, hash(s, j)), the exit from
// (seed, hash(s, exit)); both disjoint from the per-frame streams of synthetic_frames.cpp, so a frame
// depends on the seed, s and t only, never on the thread count or the order of generation.
#include "datasets/camera.hpp"
#include "labeling/pose_sampler.hpp"
#include "models/hand/hand_kinematics.hpp"
#include "models/hand/joint_limits.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::labeling {

struct SequenceSettings {
  std::size_t frames_per_sequence = 0;  // 0: independent frames (no sequences)
  int keyframe_interval = 20;           // frames between keyframes
  double keyframe_step = 0.5;           // (0, 1]: how far a keyframe moves towards a fresh sample
  double exit_probability = 0.0;        // [0, 1]: chance that a sequence has a leave-and-return segment
  int exit_frames = 15;                 // frames fully out of view
  int exit_transition_frames = 10;      // frames to slide out (and again to slide back in)
  double exit_margin_mm = 300.0;        // how far beyond the image edge the palm centre goes

  bool enabled() const { return frames_per_sequence > 0; }
  nlohmann::json to_json() const;
  // Throws hf::core::Error naming the setting when a value is out of range.
  void validate() const;
};

// Where a frame sits in the sequences.
struct SequencePosition {
  std::size_t sequence = 0, frame = 0;
};
SequencePosition sequence_position(const SequenceSettings& s, std::size_t index);
std::string sequence_name(std::size_t sequence);  // "synth-0003"

// The leave-and-return segment of one sequence, in its frame numbers: sliding out over
// [start, start + T), out over [start + T, start + T + E), sliding back over [.., start + 2T + E).
struct ExitSegment {
  bool present = false;
  std::size_t start = 0;
  int side = 1;  // +1 out through the right edge, −1 through the left
  // 0 in view, 1 fully out; eased in between.
  double amount(const SequenceSettings& s, std::size_t frame) const;
};

class PoseSequencer {
 public:
  PoseSequencer(std::shared_ptr<const hand::HandKinematics> kinematics, hand::JointLimits limits, PoseSampler sampler,
                SequenceSettings settings, datasets::Camera camera);
  // The pose of frame `index` of the set drawn with `seed`.
  hand::HandPose pose(std::uint64_t seed, std::size_t index) const;
  ExitSegment exit_segment(std::uint64_t seed, std::size_t sequence) const;
  const SequenceSettings& settings() const { return settings_; }

 private:
  hand::HandPose keyframe(std::uint64_t seed, std::size_t sequence, std::size_t j) const;
  // Keyframe k from keyframe k − 1: a step of keyframe_step towards the sampler's fresh pose k.
  hand::HandPose next_keyframe(const hand::HandPose& previous, std::uint64_t seed, std::size_t sequence, std::size_t k) const;
  std::shared_ptr<const hand::HandKinematics> kinematics_;
  hand::JointLimits limits_;
  PoseSampler sampler_;  // a copy: it holds only settings and a shared rig
  SequenceSettings settings_;
  datasets::Camera camera_;
};

// (1 − w)·a + w·b of two poses: positions and angles linearly, the rotation by slerp; shape from a.
hand::HandPose blend_poses(const hand::HandPose& a, const hand::HandPose& b, double w);

}  // namespace hf::labeling
