#include "labeling/hand_gestures.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>
#include <numbers>

namespace hf::labeling {

namespace {
constexpr double kRad = std::numbers::pi / 180.0;
}

void apply_hand_shape(const hand::HandKinematics& k, const HandShape& s, hand::HandPose& pose) {
  auto set = [&](std::string_view dof, double rad) { pose.angles_rad[hand::articulation_dof_index(dof)] = rad; };
  auto bind = [&](std::string_view dof) { return k.bind_angle_rad(hand::articulation_dof_index(dof)); };
  set("thumb_cmc_flex", bind("thumb_cmc_flex") + s.thumb_opposition * 40 * kRad);
  set("thumb_cmc_abd", bind("thumb_cmc_abd") + s.thumb_opposition * 15 * kRad);
  set("thumb_mcp_flex", s.curl[0] * 50 * kRad);
  set("thumb_ip_flex", s.curl[0] * 70 * kRad);
  static constexpr std::array<const char*, 4> fingers = {"index", "middle", "ring", "pinky"};
  static constexpr std::array<double, 4> spread_deg = {15, 2, -8, -15};
  for (int f = 0; f < 4; ++f) {
    const std::string n = fingers[f];
    const double c = s.curl[f + 1];
    set(n + "_mcp_flex", c * 80 * kRad);
    set(n + "_pip_flex", c * 100 * kRad);
    set(n + "_dip_flex", c * 100 * kRad * 2.0 / 3.0);
    set(n + "_mcp_abd", bind(n + "_mcp_abd") + s.spread * spread_deg[f] * kRad);
  }
}

const std::vector<std::string>& gesture_names() {
  static const std::vector<std::string> names = {"open",   "fist",   "pinch",  "point",  "count1", "count2",
                                                 "count3", "count4", "count5", "ok",     "grasp"};
  return names;
}

HandShape gesture_shape(std::string_view name) {
  //              curl: thumb index middle ring pinky, opposition, spread
  auto shape = [](std::array<double, 5> c, double o, double s) { return HandShape{c, o, s}; };
  if (name == "open") return shape({0.0, 0.0, 0.0, 0.0, 0.0}, 0.0, 0.8);
  if (name == "fist") return shape({0.8, 1.0, 1.0, 1.0, 1.0}, 0.6, 0.0);
  if (name == "pinch") return shape({0.35, 0.5, 0.25, 0.3, 0.35}, 0.85, 0.2);
  if (name == "point") return shape({0.7, 0.0, 1.0, 1.0, 1.0}, 0.7, 0.0);
  if (name == "count1") return shape({0.8, 0.0, 1.0, 1.0, 1.0}, 0.8, 0.0);
  if (name == "count2") return shape({0.8, 0.0, 0.0, 1.0, 1.0}, 0.8, 0.5);
  if (name == "count3") return shape({0.8, 0.0, 0.0, 0.0, 1.0}, 0.8, 0.5);
  if (name == "count4") return shape({0.8, 0.0, 0.0, 0.0, 0.0}, 0.9, 0.5);
  if (name == "count5") return shape({0.0, 0.0, 0.0, 0.0, 0.0}, 0.0, 1.0);
  if (name == "ok") return shape({0.4, 0.55, 0.1, 0.05, 0.0}, 0.9, 0.5);
  if (name == "grasp") return shape({0.3, 0.5, 0.55, 0.6, 0.65}, 0.7, 0.1);
  throw core::Error(fmt::format("unknown gesture '{}' (known: open, fist, pinch, point, count1..count5, ok, grasp)", name));
}

}  // namespace hf::labeling
