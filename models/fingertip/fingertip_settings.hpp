#pragma once
// Every threshold of the AR-glasses hand model estimator (Real-Time Hand Model Estimation from
// Depth Images for Wearable Augmented Reality Glasses), one struct per stage. Defaults: the paper's
// stated values where it gives them (blob area 0.01-0.02 m^2, 48 rays at 7.5 deg, 5-pixel median,
// one-finger width 1.5-2.1 cm, curvature over +/-0.05 m); the rest are averages of the features
// measured on CVAR P1 and P3 only (P4 and P5 are held out), rounded; see models/fingertip/README.md.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::fingertip {

struct PlaneSettings {
  bool enabled = true;
  std::string normal_method = "cross";  // "cross" (two averaged neighbour vectors) or "pcl_integral"
  int normal_step_px = 2;               // neighbour offset of the two difference vectors
  int grid_step_px = 2;                 // normals and region growing on every n-th pixel (speed)
  double max_depth_jump_mm = 30;        // neighbours further apart in depth are not on one surface
  double normal_similarity_min = 0.97;  // cosine between neighbouring normals to grow a region
  double region_max_offset_mm = 4;      // a neighbour this far off the tangent plane is not grown into
  double min_plane_area_m2 = 0.02;      // regions smaller than this are not planes (a palm is ~0.008)
  double max_fit_rms_mm = 6;            // OLS residual above this: curved surface, not a plane
  double removal_distance_mm = 9;       // pixels this close to a fitted plane are removed
};

struct BlobSettings {
  int seed_rows_px = 4;             // seeds: valid pixels in the bottom rows (egocentric wrist)
  double max_depth_jump_mm = 25;    // flood fill stops at larger steps between 8-neighbours
  double max_depth_mm = 1500;       // farther pixels are background
  // The paper's window is 0.01-0.02 m^2; CVAR's hands with 250 mm of arm measure 0.022-0.031 m^2
  // (P1, P3), so the default window is widened to hold them.
  double min_area_m2 = 0.012;
  double max_area_m2 = 0.040;
  double max_arm_length_mm = 250;   // pixels farther than this from the blob's far end are cut (forearm)
  // Far ends per cluster, each cut into its own blob: the geodesically farthest pixel, then the
  // farthest more than max_arm_length_mm from the earlier ends with at least this fraction of the
  // farthest's geodesic distance (a forearm resting on a table joins the table's cluster).
  int far_end_candidates = 3;
  // Further ends only for clusters larger than this: merged with a surface. Twice the largest hand +
  // forearm cluster of P1/P3 (0.049 m^2; p99 0.048 / 0.044).
  double max_cluster_area_m2 = 0.1;
  double min_far_end_geodesic_fraction = 0.5;
  int min_pixels = 200;
};

struct ClassifierSettings {
  int ray_count = 48;                  // 48 rays ...
  double ray_step_deg = 7.5;           // ... at 7.5 deg from the dominant direction
  // SVR output (hand 1, non-hand 0) above which a blob is a hand: 0.3 from hf-train svm's
  // leave-one-folder-out on P1/P3 (recall 99.7 / 97.8 % at 0.3 against 97.2 / 97.8 % at 0.5, the same
  // 16 of P3's 21 non-hand blobs passed at both).
  double confidence_threshold = 0.3;
};

// Stage 3d: choosing the hand among the blobs (hand_choice.hpp). A blob is a hand candidate when
// the classifier (if any) passes it and the egocentric cues hold: its palm circle's radius lies in
// the hand's range and the band where it meets the bottom edge or the forearm cut is forearm-wide.
// Among the candidates the highest score wins: confidence - nearness_weight * (depth behind the
// nearest candidate) / 100 mm + prior_weight when the palm lies within prior_gate_mm of the
// previous frame's palm (where the classifier's bar is also lowered by prior_weight); ties go to the
// larger blob. No candidate: "no hand".
struct ChoiceSettings {
  bool use_cues = true;                 // false: every blob the classifier passes is a candidate
  // Ranges that pass every P1/P3 hand blob (palm radius p10-p90 43-68 mm; the base band at a
  // forearm cut is often a sliver, width p10 16 mm on P3, so there is no lower width bound).
  double min_palm_radius_mm = 10;
  double max_palm_radius_mm = 100;
  double min_base_width_mm = 0;         // the band's width where the blob meets the edge or the cut
  double max_base_width_mm = 200;       // wider: a desk's or a table's cut
  double nearness_weight = 0.1;         // score lost per 100 mm behind the nearest candidate
  double prior_weight = 0.3;            // score gained near the previous frame's hand
  double prior_gate_mm = 80;            // palm centre within this of the previous one
};

struct WristSettings {
  double wrist_distance_mm = 75;  // walk along the contour until this far from the palm centre
  int bottom_margin_px = 2;       // contour points this close to the bottom edge meet the frame
};

struct FingertipSettings {
  int median_window_px = 5;                  // median filter on the contour depth
  double min_finger_length_mm = 20;          // tip to defect point
  double max_finger_length_mm = 160;
  double min_defect_to_palm_mm = 45;         // defect point to palm centre
  double max_defect_to_palm_mm = 185;
  double max_tip_slope_deg = 90;             // angle between palm->tip and defect->tip
  double max_defect_angle_deg = 150;         // angle at the defect point between its two edges
  double local_curvature_mm = 25;            // arc length either side for the local curvature
  double max_local_angle_deg = 145;          // tip angle over +/-local_curvature_mm (swept 130/145 on P1, P3)
  double nonlocal_curvature_mm = 50;         // arc length either side for the non-local curvature
  double max_nonlocal_angle_deg = 115;
  double min_tip_to_palm_ratio = 2.0;        // tip farther than this many palm radii
  double min_angle_from_arm_deg = 60;        // palm->tip at least this far from palm->arm
  double refine_arc_mm = 12;                 // a hull vertex moves to the farthest-from-palm point this near
  bool curvature_candidates = true;          // k-curvature peaks are candidates besides hull vertices
  double max_curvature_peak_angle_deg = 130; // a curvature peak's angle over +/-local_curvature_mm
  double curvature_peak_arc_mm = 25;         // a curvature peak is the farthest from the palm this far either side
  double valley_hysteresis_mm = 8;           // palm-distance rise that ends a valley/peak walk
  double merge_distance_mm = 18;             // candidates closer than this are one fingertip
  // The keypoint model (tip_position.hpp): the finger's end moved this far along the finger's image
  // axis (P1/P3 median of annotated pixel to finger end: 12.8 mm) ...
  double tip_inset_mm = 13;
  // ... and this far behind the visible surface along the viewing ray (P1/P3 median of annotated z
  // minus surface depth: 4.2 mm).
  double finger_radius_mm = 4;
  int tip_depth_disc_px = 2;                 // surface depth: median of the blob pixels within this radius (0-6)
  // One-finger special case: farthest hull point, curvature over +/-0.05 m, width 1.5-2.1 cm.
  double one_finger_curvature_mm = 50;
  double one_finger_max_angle_deg = 60;
  double one_finger_width_arc_mm = 30;
  double one_finger_min_width_mm = 15;
  double one_finger_max_width_mm = 21;
  int max_fingertips = 5;
};

struct TrackerSettings {
  double gate_distance_mm = 40;  // a detection within this of a track continues it
  int max_missed_frames = 10;    // an occluded tip is held at its last position this long
};

struct EstimatorSettings {
  PlaneSettings planes;
  BlobSettings blobs;
  ClassifierSettings classifier;
  ChoiceSettings choice;
  WristSettings wrist;
  FingertipSettings fingertips;
  TrackerSettings tracker;

  nlohmann::json to_json() const;
  // Unknown keys are errors (a typo must not silently fall back to a default).
  static EstimatorSettings from_json(const nlohmann::json& j, const std::string& where);
  // TOML file with tables [planes], [blobs], [classifier], [choice], [wrist], [fingertips], [tracker].
  static EstimatorSettings from_toml_file(const std::filesystem::path& path);
};

}  // namespace hf::fingertip
