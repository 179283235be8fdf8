#include "models/forest/hand_parts/depth_difference_feature.hpp"

#include <cmath>
#include <numbers>

namespace hf::forest {

namespace {
void draw_in_disc(core::RandomStream& rng, double radius, float& dx, float& dy) {
  // r = R sqrt(U) makes the density uniform over the disc's area, not over its radius.
  const double r = radius * std::sqrt(rng.uniform());
  const double a = 2.0 * std::numbers::pi * rng.uniform();
  dx = static_cast<float>(r * std::cos(a));
  dy = static_cast<float>(r * std::sin(a));
}
}  // namespace

DepthDifferenceFeature draw_depth_difference_feature(core::RandomStream& rng, double offset_radius_px_m,
                                                     double unary_fraction) {
  DepthDifferenceFeature f;
  draw_in_disc(rng, offset_radius_px_m, f.u_dx_px_m, f.u_dy_px_m);
  if (unary_fraction > 0 && rng.uniform() < unary_fraction) return f;  // v = 0: probe minus the pixel
  draw_in_disc(rng, offset_radius_px_m, f.v_dx_px_m, f.v_dy_px_m);
  return f;
}

}  // namespace hf::forest
