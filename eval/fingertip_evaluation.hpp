#pragma once
// The AR-glasses paper's fingertip evaluation on any FrameSource with per-frame fingertip
// visibility (CVAR's visible_fingertips.txt): a visible ground-truth tip (the tip joints of
// joint.txt, in 3D) is correct when a detected fingertip lies within 15 mm. Detected tips carry no
// finger identity, so they are matched one-to-one to the visible tips with the Hungarian
// assignment of hf::eval::match_fingertips (most correct tips first, then least total distance).
// Held (tracked, not seen) tips are not predictions here. Per folder, with the paper's Table 1.
//
// Each missed visible tip is attributed to the first stage that lost it (the error analysis):
//   no_hand_blob      no cluster from the bottom edge in the area window (stage 2)
//   rejected_blob     clusters found, none passed the classifier and the cues: "no hand" (stage 3)
//   candidate_rejected a candidate within 15 mm was rejected by a threshold (stage 5; by test name)
//   candidate_depth_off no candidate within 15 mm in 3D, but one within 15 mm in the image (its
//                     viewing ray passes within 15 mm of the truth): only its depth is off, while
//                     the image's depth at the annotated pixel agrees with the annotation
//   candidate_depth_off_beyond_ceiling  the same, where even the image's depth at the annotated
//                     pixel is more than 15 mm from the annotation (no depth read can fix these)
//   tip_off_the_chosen_blob  no candidate near the tip, which lies more than 15 mm (at its depth) outside
//                     the chosen blob's outline: stage 2 kept the wrong cluster or cut the hand away
//   no_candidate      no hull/curvature candidate near the tip even in the image, the tip on the
//                     chosen blob (stage 5 missed the finger)
//   localisation      an accepted candidate within 15 mm, but the 3D tip after the inset is not
//   merged_or_capped  an accepted candidate within 15 mm lost to merging or the five-tip cap
#include "datasets/frame.hpp"
#include "eval/distribution.hpp"
#include "eval/fingertip_visibility.hpp"
#include "models/fingertip/hand_model.hpp"
#include "models/fingertip/hand_model_estimator.hpp"

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hf::eval {

// Paper's Table 1 accuracy per CVAR folder (fraction), absent folders give nullopt.
std::optional<double> paper_fingertip_accuracy(const std::string& folder);

struct FolderFingertipAccuracy {
  std::string folder;
  std::size_t frames = 0;
  std::size_t frames_with_hand = 0;
  std::size_t visible_tips = 0;
  std::size_t correct_tips = 0;
  // Visible tips whose annotated (u, v), back-projected with the image's surface depth there (read
  // as the estimator reads it) and moved the finger radius along the viewing ray, lie within 15 mm
  // of the annotated 3D tip: the ceiling of any tip read off the depth image with the keypoint model.
  std::size_t visible_tips_depth_agrees = 0;
  std::size_t visible_tips_surface_agrees = 0;  // the same without the finger radius (bare surface)
  std::size_t correct_tips_image_plane = 0;  // the same matching on image_plane_distance_mm (eval/fingertip_accuracy.hpp)
  std::array<std::size_t, 5> visible_per_finger{}, correct_per_finger{};  // thumb first, 3D metric
  std::size_t frames_with_plane = 0;            // stage 1 removed at least one plane
  std::vector<double> plane_cells_with_normal_fraction, plane_largest_region_m2;  // stage 1 diagnostics per frame
  std::size_t frames_no_hand = 0;                // the estimator reported "no hand"
  std::size_t frames_no_hand_with_visible_tips = 0;
  // Blobs in the area window labelled by the annotation (hand: the mean of the annotated joints
  // projects inside the blob's outline), and whether the classifier passed them.
  std::size_t hand_blobs = 0, hand_blobs_passed = 0, non_hand_blobs = 0, non_hand_blobs_passed = 0;
  std::size_t frames_with_hand_blob = 0, frames_hand_blob_chosen = 0;  // the choice against that label
  std::vector<double> hand_blob_palm_radius_mm, hand_blob_base_width_mm, non_hand_blob_palm_radius_mm,
      non_hand_blob_base_width_mm;
  std::size_t detected_tips = 0;          // predictions (all frames)
  std::size_t detected_tips_matched = 0;  // predictions that made a tip correct
  double tip_error_sum_mm = 0;            // over correct tips
  std::map<std::string, std::size_t> missed_by_stage;
  std::map<std::string, std::size_t> rejected_by_test;  // candidate_rejected, per threshold
  // Per visible tip with a detection on its viewing ray (within 15 mm of it at the tip's depth):
  // that detection's z minus the annotated z. Negative: the detection is in front of the annotation.
  std::vector<double> on_ray_depth_error_mm;
  double accuracy() const { return visible_tips ? static_cast<double>(correct_tips) / visible_tips : 0.0; }
  double image_plane_accuracy() const {
    return visible_tips ? static_cast<double>(correct_tips_image_plane) / visible_tips : 0.0;
  }
  // Classifier precision / recall over the labelled blobs (1 when there is nothing to count).
  double classifier_precision() const {
    const std::size_t passed = hand_blobs_passed + non_hand_blobs_passed;
    return passed ? static_cast<double>(hand_blobs_passed) / passed : 1.0;
  }
  double classifier_recall() const { return hand_blobs ? static_cast<double>(hand_blobs_passed) / hand_blobs : 1.0; }
  double depth_agreement() const {
    return visible_tips ? static_cast<double>(visible_tips_depth_agrees) / visible_tips : 0.0;
  }
  double surface_agreement() const {
    return visible_tips ? static_cast<double>(visible_tips_surface_agrees) / visible_tips : 0.0;
  }
  double precision() const { return detected_tips ? static_cast<double>(detected_tips_matched) / detected_tips : 0.0; }
  nlohmann::json to_json() const;
};

struct FrameFingertipResult {
  std::string frame_id;
  std::string folder;
  fingertip::HandModel model;
  int visible = 0, correct = 0;
};

struct FingertipEvaluation {
  std::vector<FolderFingertipAccuracy> folders;  // in first-seen order
  FolderFingertipAccuracy total;                 // all frames pooled (folder "all")
  std::vector<FrameFingertipResult> frames;
};

// visibility(i, frame) gives frame i's flags thumb first, or nullptr to skip the frame
// (unannotated); tip_joints are the indices of the five tips in the source's layout, thumb first
// (BenchmarkJoints::fingertips). `on_frame` (may be empty) is called after each frame.
using VisibilityLookup = std::function<const eval::FingertipFlags*(std::size_t, const datasets::Frame&)>;
FingertipEvaluation evaluate_fingertips(const datasets::FrameSource& source, const std::vector<int>& tip_joints,
                                        const VisibilityLookup& visibility, const fingertip::HandModelEstimator& estimator,
                                        bool keep_frames, const std::function<void()>& on_frame = {});

}  // namespace hf::eval
