#pragma once
// The depth-difference test of Shotton et al. (CVPR 2011, Eq. 1), as used for hand parts by
// Keskin et al. (ECCV 2012) and the guided-optimisation paper's RDF:
//   F_{u,v}(I, x) = I(x + u / I(x)) - I(x + v / I(x))
// The offsets u, v are in pixel·metres and divided by the depth at x in metres, which makes the
// feature invariant to the hand's distance from the camera; the image's probe ratios
// (probe_ratios.hpp) carry them from the training camera's pixels to the frame's. Off-image, invalid and
// non-segmented probes read the background depth (probe_image.hpp).
#include "datasets/core/random_stream.hpp"
#include "models/forest/hand_parts/probe_image.hpp"

#include <cstdint>

namespace hf::forest {

struct DepthDifferenceFeature {
  float u_dx_px_m = 0, u_dy_px_m = 0;  // first probe offset
  float v_dx_px_m = 0, v_dy_px_m = 0;  // second probe offset
  bool operator==(const DepthDifferenceFeature&) const = default;
};

// Both offsets uniform in the disc of radius `offset_radius_px_m`; with probability
// `unary_fraction` the second offset is zero, F = I(x + u / I(x)) - I(x): the probe's depth
// relative to the pixel itself (how far a finger stands out of the palm), which a difference of
// two displaced probes cannot express. No extra random draw when unary_fraction is 0, so the
// feature stream of earlier models is unchanged.
DepthDifferenceFeature draw_depth_difference_feature(core::RandomStream& rng, double offset_radius_px_m,
                                                     double unary_fraction = 0.0);

// Round-half-up without a libm call: the bias keeps the value positive for any offset that can
// land on the image, so truncation equals floor(v + 0.5). Far-off-image probes stay off-image.
inline int round_offset_px(float v) { return static_cast<int>(v + 65536.5f) - 65536; }

// The offset scale of pixel x per axis, px per px·m: 1000 / I(x) in mm (Eq. 1's division by the
// depth in metres) times the image's probe ratio on that axis (probe_ratios.hpp). Float operations
// in this order: with ratio 1.0f the product is 1000 / I(x) itself.
struct ProbeScale {
  float x = 0, y = 0;
};
inline ProbeScale probe_scale(float depth_mm, ProbeRatios ratios) {
  const float px_per_px_m = 1000.0f / depth_mm;
  return {px_per_px_m * ratios.x, px_per_px_m * ratios.y};
}

// F_{u,v}(I, x) in mm at pixel (x, y), with `scale` = probe_scale(I(x), image.ratios())
// (precomputed once per pixel by the trainer and the walks).
inline float depth_difference_at_scale_mm(const DepthDifferenceFeature& f, const ProbeImage& image, int x, int y,
                                          ProbeScale scale) {
  const int ux = x + round_offset_px(f.u_dx_px_m * scale.x);
  const int uy = y + round_offset_px(f.u_dy_px_m * scale.y);
  const int vx = x + round_offset_px(f.v_dx_px_m * scale.x);
  const int vy = y + round_offset_px(f.v_dy_px_m * scale.y);
  return static_cast<float>(image.at(ux, uy)) - static_cast<float>(image.at(vx, vy));
}

// F_{u,v}(I, x) in mm at pixel (x, y) of depth `depth_mm` (= I(x), > 0).
inline float depth_difference_mm(const DepthDifferenceFeature& f, const ProbeImage& image, int x, int y,
                                 float depth_mm) {
  return depth_difference_at_scale_mm(f, image, x, y, probe_scale(depth_mm, image.ratios()));
}

}  // namespace hf::forest
