#include "models/forest/hand_parts/probe_ratios.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::forest {

void check_training_camera(const datasets::Camera& c, const std::string& where) {
  auto fail = [&](const char* field, double value, const char* need) {
    throw core::Error(fmt::format("{}: training camera field '{}' is {} ({})", where, field, value, need));
  };
  // The ratios divide by the focal lengths: they must be finite and positive.
  if (!std::isfinite(c.fx_px) || c.fx_px <= 0) fail("camera_fx_px", c.fx_px, "must be finite and > 0");
  if (!std::isfinite(c.fy_px) || c.fy_px <= 0) fail("camera_fy_px", c.fy_px, "must be finite and > 0");
  if (!std::isfinite(c.cx_px)) fail("camera_cx_px", c.cx_px, "must be finite");
  if (!std::isfinite(c.cy_px)) fail("camera_cy_px", c.cy_px, "must be finite");
  if (c.width_px < 1) fail("camera_width_px", c.width_px, "must be >= 1");
  if (c.height_px < 1) fail("camera_height_px", c.height_px, "must be >= 1");
}

}  // namespace hf::forest
