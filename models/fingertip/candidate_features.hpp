#pragma once
// The six features of a fingertip candidate (stage 5), plus its distance to the palm in palm radii.
namespace hf::fingertip {

struct CandidateFeatures {
  double finger_length_mm = 0;    // tip to the defect's deepest point (one-finger case: finger width)
  double defect_to_palm_mm = 0;   // the defect's deepest point to the palm centre
  double tip_slope_deg = 0;       // angle between palm->tip and defect->tip
  double defect_angle_deg = 0;    // angle at the defect point between its two edges
  double local_angle_deg = 0;     // contour angle at the tip over +/-local_curvature_mm
  double nonlocal_angle_deg = 0;  // over +/-nonlocal_curvature_mm (one-finger case: +/-0.05 m)
  double tip_to_palm_ratio = 0;   // tip to palm centre over the palm radius
};

}  // namespace hf::fingertip
