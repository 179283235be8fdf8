#pragma once
// Where CVAR puts a fingertip relative to what the depth image shows, measured per visible tip so
// that the 3D keypoint model of tip_position has measured (not guessed) defaults:
//   depth_behind_surface_mm  annotated z minus the surface depth at the annotated pixel (median of
//                            the hand-blob pixels within 2 px): the finger radius the annotation
//                            sits behind the visible skin, if the annotation is on the finger's axis
//   inset_mm                 distance in the image, in mm at the surface depth, from the annotated
//                            pixel to the end of the finger along the finger's image direction
//                            (DIP -> tip projected): the walk stops at the silhouette or at a depth
//                            step (a finger seen against the palm ends at a depth edge, not at the
//                            silhouette); negative when the annotated pixel lies off the finger
// Measured on the tuning folders only (P1, P3); `hf-eval tip-stats` prints and saves them.
#include "datasets/frame.hpp"
#include "eval/distribution.hpp"
#include "eval/fingertip_visibility.hpp"
#include "models/fingertip/hand_model_estimator.hpp"

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::eval {

struct TipAnnotationSample {
  std::string folder;
  int finger = 0;                  // 0 thumb ... 4 pinky
  bool has_surface = false;        // a blob pixel within 2 px of the annotated pixel
  double depth_behind_surface_mm = 0;
  bool has_inset = false;          // the finger direction is defined (DIP and tip >= 2 px apart)
  double inset_mm = 0;
  bool ends_at_depth_edge = false; // the walk stopped at a depth step rather than the silhouette
};

struct TipAnnotationSettings {
  double depth_edge_mm = 12;    // a step this large between consecutive walk pixels ends the finger
  double max_walk_mm = 60;      // walks longer than this are abandoned (no finger end found)
  int surface_radius_px = 2;    // the surface depth: median of the blob pixels this near the pixel
};

// The samples of one frame: `tips`/`dips` are the joint indices of the five tips and their parent
// joints (thumb first), `visible` the flags; blobs come from the estimator's stages 1-2.
std::vector<TipAnnotationSample> measure_tip_annotations(const datasets::Frame& frame, const std::vector<int>& tips,
                                                         const std::vector<int>& dips,
                                                         const eval::FingertipFlags& visible,
                                                         const fingertip::HandModelEstimator& estimator,
                                                         const TipAnnotationSettings& settings);

struct TipAnnotationSummary {
  std::string group;  // "all", a folder, or a finger name
  std::size_t tips = 0;
  Distribution depth_behind_surface_mm;
  Distribution inset_mm;
  std::size_t ends_at_depth_edge = 0;
  nlohmann::json to_json() const;
};

// One summary over all samples, then one per folder, then one per finger.
std::vector<TipAnnotationSummary> summarise_tip_annotations(const std::vector<TipAnnotationSample>& samples);

}  // namespace hf::eval
