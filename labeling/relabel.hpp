#pragma once
// Relabelling annotated frames (any FrameSource): fit the rig to each frame's joints by IK, label
// every valid pixel by ray casting (part_labeler.hpp), compare with the nearest-bone baseline, and
// optionally write the labelled frames as a dataset pack (the source's joints and layout, the
// fitted pose, the part labels).
#include "datasets/core/progress.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/frame.hpp"
#include "labeling/nearest_bone_labeler.hpp"
#include "labeling/part_labeler.hpp"
#include "models/hand/hand_ik.hpp"

#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::labeling {

struct RelabelSettings {
  hand::HandIkSettings ik;
  PartLabelSettings label;
  std::size_t max_frames = 0;  // 0: all
  // Annotations that mark joints on the visible skin (depth read off the depth map, as CVAR's appear
  // to) lie in front of the bones the rig's joints sit on: each annotated joint is moved this far away
  // from the camera along its viewing ray before fitting. 0 for annotations of joint centres.
  double surface_to_joint_depth_mm = 0.0;
  // Depth alignment after the IK fit: joints alone leave the model's surface a few to tens of mm in
  // front of or behind the measured one (annotation depth, palm thickness), which the labeller then
  // reports as disagreement. Each iteration renders the fitted hand, takes the median of measured
  // minus rendered depth over pixels where both exist and differ by less than the window, and scales
  // the hand about the camera centre so that its wrist moves that far in depth: every point slides
  // along its own viewing ray and the projection stays (a one-parameter ICP along depth).
  int depth_alignment_iterations = 0;
  double depth_alignment_window_mm = 40.0;
  nlohmann::json to_json() const;
};

struct FrameRelabel {
  datasets::Frame frame;  // with parts
  hand::HandIkResult ik;
  double depth_shift_mm = 0;  // the depth alignment's total slide (0 without it)
  LabelStats stats;
  LabelAgreement nearest_agreement;  // ray-cast vs nearest-bone labels of the same frame
  std::size_t rays_cast = 0;
};

struct RelabelSummary {
  std::size_t frames = 0;
  std::vector<double> ik_mean_residual_mm;   // per frame
  std::vector<double> unlabelled_fraction;   // per frame, of its hand pixels
  std::vector<double> depth_shift_mm;        // per frame, the depth alignment's slide
  std::vector<double> joint_residual_sum_mm; // per canonical joint, summed over frames where valid
  std::vector<std::size_t> joint_residual_count;
  LabelStats stats;
  LabelAgreement nearest_agreement;
  std::size_t rays_cast = 0;
  nlohmann::json to_json() const;
};

// Relabels one frame with `renderer` (one per thread). Throws hf::core::Error naming the frame when its
// joints cannot be fitted.
FrameRelabel relabel_frame(const datasets::Frame& frame, HandRenderer& renderer, const hand::HandIk& ik, const RelabelSettings& settings);

// Relabels every frame of `source` in parallel batches; frames reach `sink` (may be empty) in order.
RelabelSummary relabel_source(const datasets::FrameSource& source, std::shared_ptr<const hand::HandKinematics> kinematics,
                              const RelabelSettings& settings, const std::function<void(FrameRelabel&&)>& sink,
                              core::Progress* progress = nullptr);

}  // namespace hf::labeling
