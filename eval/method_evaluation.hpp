#pragma once
// Every figure of one method against the ground truth: per-joint errors and their statistics,
// the three success curves with their areas, per-frame error with its cumulative moving average,
// per-sequence mean error and mean fingertip error, and (with visibility annotations) fingertip
// detection accuracy.
//
// Conventions (docs/datasets.md, "the community's evaluation convention"):
//   - mean_error_mm: per frame the mean over its evaluated joints, then the mean over frames
//     (equal to the mean over all joint errors when every frame has the same joints);
//   - a joint whose ground truth is invalid is not evaluated; a joint whose prediction is missing
//     or NaN is a failure: it fails every threshold of every curve (its frame fails the frame
//     curves) and is counted in `failed` of the statistics, which are computed over the rest.
#include "datasets/pose_set.hpp"
#include "eval/error_statistics.hpp"
#include "eval/fingertip_accuracy.hpp"
#include "eval/fingertip_visibility.hpp"
#include "eval/frame_range.hpp"
#include "eval/joint_errors.hpp"
#include "eval/success_curve.hpp"
#include "eval/thresholds.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hf::eval {

struct EvaluationOptions {
  ThresholdRange thresholds;
  std::vector<std::string> joints;  // joint names of the ground truth's set to evaluate; empty = all
  double fingertip_radius_mm = kFingertipRadiusMm;
  const FingertipVisibility* visibility = nullptr;  // enables fingertip detection accuracy
};

struct SequenceSummary {
  std::string name;
  std::size_t frame_count = 0;
  ErrorStatistics frame_mean_error;      // per-frame mean joint error over the sequence
  ErrorStatistics frame_fingertip_error; // per-frame mean over the five tips (Dexter1's figure)
  std::optional<FingertipAccuracy> fingertip_detection;  // CVAR/AR-glasses figure
};

struct MethodEvaluation {
  std::string name;
  std::string source;                    // file the predictions came from
  std::string joint_set;                 // ground truth's joint set
  FrameRange frames;                     // ground-truth frames evaluated
  std::vector<std::string> frame_ids, sequences;  // of the evaluated frames
  std::vector<int> joint_indices;        // evaluated joints (indices into the joint set)
  std::vector<std::string> joint_names;
  JointErrors errors;                    // every joint of the set, evaluated or not
  std::vector<double> frame_mean_error_mm, frame_max_error_mm;
  std::vector<double> cumulative_mean_error_mm;  // running mean of frame_mean_error_mm (finite frames)
  std::vector<ErrorStatistics> per_joint;        // parallel to joint_indices
  ErrorStatistics frame_mean_error;      // -> mean_error_mm, median_error_mm, std_error_mm
  ErrorStatistics joint_error;           // over every evaluated joint error
  SuccessCurve max_error_success, mean_error_success, joint_success;
  std::vector<SequenceSummary> per_sequence;     // in order of first appearance
  std::optional<FingertipAccuracy> fingertip_detection;
  std::size_t frames_without_ground_truth = 0;
};

// gt_frames: the ground truth restricted to the evaluated frames (`frames` names where they sit
// in the whole set); prediction: the same frames, already in the ground truth's joint set.
MethodEvaluation evaluate_method(const std::string& name, const std::string& source, const datasets::PoseSet& gt_frames,
                                 const FrameRange& frames, const datasets::PoseSet& prediction, const EvaluationOptions& options);

// Running mean of the finite values; NaN/inf entries repeat the previous mean (NaN before the first).
std::vector<double> cumulative_moving_average(const std::vector<double>& values);

}  // namespace hf::eval
