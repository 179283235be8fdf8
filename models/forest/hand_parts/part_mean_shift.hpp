#pragma once
// Joint proposals from per-pixel labels, the classic baseline (Shotton et al. CVPR 2011, Sec. 3;
// Keskin et al. 2012): per part c, a weighted Gaussian-kernel density over the classified 3D
// points, f_c(x) ∝ sum_i w_ic exp(-|x - x_i|^2 / b_c^2), with w_ic = P(c | I, x_i) · z_i^2 (the
// pixel's surface area grows with the square of its depth; Shotton's Eq. 7). Points with
// P(c) below `min_probability` are left out (Shotton's λ_c). Mean shift runs from several
// seeds; the mode of highest density is the part's centre.
#include "datasets/frame.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/part_joint_regressor.hpp"

namespace hf::forest {

struct MeanShiftSettings {
  double bandwidth_mm = 20.0;
  double min_probability = 0.2;
  int seeds = 6;            // the highest-weight point, then points spread over the weight ranking
  int max_iterations = 30;
  double tolerance_mm = 0.1;
};

// Part centres of the 17 labelled parts (palm .. forearm); a part with no point above
// min_probability is invalid.
PartCentres part_modes(const FrameLabelling& labels, const datasets::Frame& frame, const MeanShiftSettings& settings);

}  // namespace hf::forest
