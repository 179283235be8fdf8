#include "models/rer/perturbed_samples.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "models/cdo/labelled_cloud.hpp"
#include "models/rer/state_perturbation.hpp"

#include <fmt/format.h>
#include <optional>

namespace hf::rer {

Eigen::VectorXd joints_to_state(const datasets::JointPositions& joints) {
  return Eigen::Map<const Eigen::VectorXd>(joints.xyz_mm.data(), 3 * joints.size());
}

Eigen::Matrix3Xd state_to_joints(const Eigen::VectorXd& state) {
  return Eigen::Map<const Eigen::Matrix3Xd>(state.data(), 3, state.size() / 3);
}

namespace {

bool complete(const datasets::JointPositions& j) {
  if (j.size() != datasets::canonical::kCount) return false;
  for (int k = 0; k < j.size(); ++k)
    if (!j.valid[k] || !j.xyz_mm.col(k).allFinite()) return false;
  return true;
}

// What one frame gives: its samples' converged states, or why it gives none.
struct FrameSamples {
  std::vector<Eigen::VectorXd> start;
  Eigen::VectorXd truth;
  bool hand = false, has_truth = false;
  std::size_t simulated = 0, reinitialised = 0;
};

FrameSamples frame_samples(cdo::CdoTracker& tracker, const forest::HandPartForest& forest, const datasets::Frame& f, std::size_t index,
                           const PerturbationSettings& s) {
  FrameSamples out;
  const datasets::JointPositions truth = datasets::canonical_joints(f);
  if (!complete(truth)) return out;
  out.has_truth = true;
  out.truth = joints_to_state(truth);
  const cdo::CdoSettings& cs = tracker.settings();
  const cdo::LabelledCloud cloud = cdo::labelled_cloud(f, forest, cs.segmentation, cs.cloud, index);
  if (cloud.points.size() < static_cast<std::size_t>(cs.tracking.min_points)) return out;
  out.hand = true;
  const hand::HandPose initial = tracker.initial_pose(cloud.points);
  for (int p = 0; p < s.perturbations_per_frame; ++p) {
    tracker.set_state(tracker.bodies_at(perturb_pose(initial, s, tracker.limits(), index, p)));
    std::optional<datasets::JointPositions> last;
    for (int step = 0; step < s.convergence_max_frames; ++step) {
      const cdo::TrackedFrame t = tracker.track_points(cloud.points);
      ++out.simulated;
      out.reinitialised += t.reinitialised;
      const bool converged = last && (t.joints.xyz_mm - last->xyz_mm).colwise().norm().maxCoeff() < s.convergence_tolerance_mm;
      last = t.joints;
      if (converged) break;
    }
    out.start.push_back(joints_to_state(*last));
  }
  return out;
}

// The tracked pass: every frame in order through one tracker, as hf-predict runs it over sequences.
struct TrackedSample {
  std::size_t frame;
  Eigen::VectorXd start, truth;
};

std::vector<TrackedSample> tracked_samples(const datasets::FrameSource& data, const TrackerParts& parts, std::size_t* simulated,
                                           std::size_t* reinitialised) {
  cdo::CdoTracker tracker(parts.kinematics, parts.forest, parts.settings);
  std::vector<TrackedSample> out;
  std::string sequence;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const datasets::Frame f = data.load(i);
    if (i == 0 || f.sequence != sequence) tracker.reset(), sequence = f.sequence;
    const cdo::TrackedFrame t = tracker.track(f, i);
    ++*simulated;
    *reinitialised += t.reinitialised;
    const datasets::JointPositions truth = datasets::canonical_joints(f);
    if (t.hand && complete(truth) && complete(t.joints)) out.push_back({i, joints_to_state(t.joints), joints_to_state(truth)});
  }
  return out;
}

}  // namespace

PerturbedSamples make_perturbed_samples(const datasets::FrameSource& data, const TrackerParts& parts, const PerturbationSettings& s) {
  const std::size_t n = data.size();
  std::vector<FrameSamples> per_frame(n);
  core::ParallelFailures failures;
#pragma omp parallel
  {
    std::optional<cdo::CdoTracker> tracker;
#pragma omp for schedule(dynamic)
    for (std::size_t i = 0; i < n; ++i)
      failures.run(i, [&] {
        if (!tracker) tracker.emplace(parts.kinematics, parts.forest, parts.settings);
        per_frame[i] = frame_samples(*tracker, *parts.forest, data.load(i), i, s);
      });
  }
  failures.rethrow();
  PerturbedSamples out;
  out.frames = n;
  std::vector<TrackedSample> tracked;
  if (s.tracked_samples) tracked = tracked_samples(data, parts, &out.simulated_frames, &out.reinitialisations);
  out.tracked = tracked.size();
  std::size_t count = tracked.size();
  for (const FrameSamples& f : per_frame) count += f.start.size();
  if (count == 0) throw core::Error(fmt::format("{}: no frame gives an RER training sample (a hand the tracker sees and all 21 joints)", data.name()));
  out.start.resize(kStateSize, static_cast<Eigen::Index>(count));
  out.truth.resize(kStateSize, static_cast<Eigen::Index>(count));
  Eigen::Index c = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const FrameSamples& f = per_frame[i];
    out.frames_without_truth += !f.has_truth;
    out.frames_without_hand += f.has_truth && !f.hand;
    out.simulated_frames += f.simulated;
    out.reinitialisations += f.reinitialised;
    for (const Eigen::VectorXd& st : f.start) {
      out.frame.push_back(i);
      out.start.col(c) = st;
      out.truth.col(c) = f.truth;
      ++c;
    }
  }
  for (const TrackedSample& t : tracked) {
    out.frame.push_back(t.frame);
    out.start.col(c) = t.start;
    out.truth.col(c) = t.truth;
    ++c;
  }
  return out;
}

}  // namespace hf::rer
