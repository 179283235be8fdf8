#include "labeling/pose_sequence.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/random_stream.hpp"
#include "datasets/core/setting_limits.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hf::labeling {

namespace {

// Stream numbers of the sequences' draws: the top bit set keeps them apart from the per-frame streams
// 4·i + part of synthetic_frames.cpp (i < 2^61).
constexpr std::uint64_t kExitTag = 0xFFFF'FFFFull;
std::uint64_t sequence_stream(std::size_t sequence, std::uint64_t j) {
  const std::uint64_t h = core::splitmix64_mix(core::splitmix64_mix(static_cast<std::uint64_t>(sequence) + 0x5e95ull) ^ (j * 0x9e3779b97f4a7c15ull));
  return (1ull << 63) | (h >> 1);
}

double eased(double f) { return f * f * (3.0 - 2.0 * f); }

}  // namespace

nlohmann::json SequenceSettings::to_json() const {
  return {{"frames_per_sequence", frames_per_sequence}, {"keyframe_interval", keyframe_interval},
          {"keyframe_step", keyframe_step},             {"exit_probability", exit_probability},
          {"exit_frames", exit_frames},                 {"exit_transition_frames", exit_transition_frames},
          {"exit_margin_mm", exit_margin_mm}};
}

void SequenceSettings::validate() const {
  const auto fail = [](const char* key, const std::string& range) {
    throw core::Error(fmt::format("synth: setting 'sequence.{}' must be {}", key, range));
  };
  if (frames_per_sequence > core::kMaxFrames) fail("frames_per_sequence", fmt::format("in [0, {}]", core::kMaxFrames));
  if (keyframe_interval < 1 || keyframe_interval > 100000) fail("keyframe_interval", "in [1, 100000]");
  if (!(keyframe_step > 0 && keyframe_step <= 1)) fail("keyframe_step", "in (0, 1]");
  if (!(exit_probability >= 0 && exit_probability <= 1)) fail("exit_probability", "in [0, 1]");
  if (exit_frames < 1 || exit_frames > 100000) fail("exit_frames", "in [1, 100000]");
  if (exit_transition_frames < 1 || exit_transition_frames > 100000) fail("exit_transition_frames", "in [1, 100000]");
  if (!(exit_margin_mm >= 0 && exit_margin_mm <= 10000)) fail("exit_margin_mm", "in [0, 10000]");
}

SequencePosition sequence_position(const SequenceSettings& s, std::size_t index) {
  if (!s.enabled()) return {0, index};
  return {index / s.frames_per_sequence, index % s.frames_per_sequence};
}

std::string sequence_name(std::size_t sequence) { return fmt::format("synth-{:04d}", sequence); }

double ExitSegment::amount(const SequenceSettings& s, std::size_t frame) const {
  if (!present || frame < start) return 0.0;
  const double t = static_cast<double>(frame - start), T = s.exit_transition_frames, E = s.exit_frames;
  if (t < T) return eased((t + 1) / T);  // the last sliding frame is fully out
  if (t < T + E) return 1.0;
  if (t < 2 * T + E) return eased(1.0 - (t - T - E + 1) / T);
  return 0.0;
}

hand::HandPose blend_poses(const hand::HandPose& a, const hand::HandPose& b, double w) {
  hand::HandPose p = a;
  p.wrist_position_mm = (1 - w) * a.wrist_position_mm + w * b.wrist_position_mm;
  for (int d = 0; d < hand::kArticulationDofs; ++d) p.angles_rad[d] = (1 - w) * a.angles_rad[d] + w * b.angles_rad[d];
  const auto quaternion = [](const Eigen::Vector3d& aa) {
    const double angle = aa.norm();
    return angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, aa / angle)) : Eigen::Quaterniond::Identity();
  };
  const Eigen::AngleAxisd r(quaternion(a.rotation_axis_angle).slerp(w, quaternion(b.rotation_axis_angle)));
  p.rotation_axis_angle = r.angle() * r.axis();
  return p;
}

PoseSequencer::PoseSequencer(std::shared_ptr<const hand::HandKinematics> kinematics, hand::JointLimits limits, PoseSampler sampler,
                             SequenceSettings settings, datasets::Camera camera)
    : kinematics_(std::move(kinematics)), limits_(std::move(limits)), sampler_(std::move(sampler)), settings_(settings), camera_(std::move(camera)) {
  settings_.validate();
}

hand::HandPose PoseSequencer::next_keyframe(const hand::HandPose& previous, std::uint64_t seed, std::size_t sequence,
                                            std::size_t k) const {
  core::FrameRandomStream rng(seed, sequence_stream(sequence, k));
  return blend_poses(previous, sampler_.sample(rng), settings_.keyframe_step);  // keeps keyframe 0's shape
}

hand::HandPose PoseSequencer::keyframe(std::uint64_t seed, std::size_t sequence, std::size_t j) const {
  core::FrameRandomStream first(seed, sequence_stream(sequence, 0));
  hand::HandPose pose = sampler_.sample(first);
  for (std::size_t k = 1; k <= j; ++k) pose = next_keyframe(pose, seed, sequence, k);
  return pose;
}

ExitSegment PoseSequencer::exit_segment(std::uint64_t seed, std::size_t sequence) const {
  core::FrameRandomStream rng(seed, sequence_stream(sequence, kExitTag));
  ExitSegment e;
  e.present = rng.bernoulli(settings_.exit_probability);
  e.side = rng.bernoulli(0.5) ? 1 : -1;
  // Starts uniformly in the middle half of the sequence where it fits, centred where it does not.
  const std::size_t F = settings_.frames_per_sequence;
  const std::size_t span = 2 * static_cast<std::size_t>(settings_.exit_transition_frames) + static_cast<std::size_t>(settings_.exit_frames);
  const std::size_t lo = F / 4, hi = F > span + F / 4 ? F - span - F / 4 : 0;
  const double u = rng.uniform();
  e.start = hi > lo ? lo + std::min(hi - lo, static_cast<std::size_t>(u * static_cast<double>(hi - lo + 1)))
                    : (F > span ? (F - span) / 2 : 0);
  return e;
}

hand::HandPose PoseSequencer::pose(std::uint64_t seed, std::size_t index) const {
  const SequencePosition at = sequence_position(settings_, index);
  const auto K = static_cast<std::size_t>(settings_.keyframe_interval);
  const std::size_t j = at.frame / K;
  const double f = static_cast<double>(at.frame % K) / static_cast<double>(K);
  const hand::HandPose a = keyframe(seed, at.sequence, j);
  // Keyframe j + 1 is one step of the walk from keyframe j, not a second walk from keyframe 0.
  hand::HandPose pose = f > 0 ? blend_poses(a, next_keyframe(a, seed, at.sequence, j + 1), eased(f)) : a;
  limits_.clamp(pose);

  const ExitSegment exit = exit_segment(seed, at.sequence);
  if (const double amount = exit.amount(settings_, at.frame); amount > 0) {
    // Slide sideways in the camera's x until the wrist's projection is exit_margin_mm beyond the edge.
    const Eigen::Vector3d uvd = camera_.xyz_to_uvd(pose.wrist_position_mm);
    const double z = std::max(1.0, uvd.z()), margin_px = settings_.exit_margin_mm * camera_.fx_px / z;
    const double u_out = exit.side > 0 ? camera_.width_px + margin_px : -margin_px;
    const Eigen::Vector3d out = camera_.uvd_to_xyz(Eigen::Vector3d(u_out, uvd.y(), uvd.z()));
    pose.wrist_position_mm += amount * (out - pose.wrist_position_mm);
  }
  return pose;
}

}  // namespace hf::labeling
