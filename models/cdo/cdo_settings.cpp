#include "models/cdo/cdo_settings.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/toml_settings.hpp"

#include <fmt/format.h>
#include <string_view>

namespace hf::cdo {

namespace {
// One list of (table, key, field) for TOML, JSON and their errors.
template <typename S, typename F>
void visit(S& s, F&& f) {
  auto& v = s.solver;
  f("solver", "frame_rate_hz", v.frame_rate_hz);
  f("solver", "substeps_per_frame", v.substeps_per_frame);
  f("solver", "iterations_per_substep", v.iterations_per_substep);
  f("solver", "skeleton_iterations", v.skeleton_iterations);
  f("solver", "position_iterations", v.position_iterations);
  f("solver", "density_g_per_mm3", v.density_g_per_mm3);
  f("solver", "point_stiffness_hz", v.point_stiffness_hz);
  f("solver", "point_damping_ratio", v.point_damping_ratio);
  f("solver", "point_max_delta_velocity_mm_per_s", v.point_max_delta_velocity_mm_per_s);
  f("solver", "point_visible_surface", v.point_visible_surface);
  f("solver", "joint_baumgarte", v.joint_baumgarte);
  f("solver", "collisions", v.collisions);
  f("solver", "contact_slop_mm", v.contact_slop_mm);
  f("solver", "contact_margin_mm", v.contact_margin_mm);
  f("solver", "linear_damping_per_s", v.linear_damping_per_s);
  f("solver", "angular_damping_per_s", v.angular_damping_per_s);
  auto& c = s.cloud;
  f("cloud", "voxel_size_mm", c.voxel_size_mm);
  f("cloud", "min_points_per_voxel", c.min_points_per_voxel);
  f("cloud", "max_points", c.max_points);
  f("cloud", "seed", c.seed);
  auto& g = s.segmentation;
  f("segmentation", "radius_mm", g.radius_mm);
  f("segmentation", "depth_step_mm", g.depth_step_mm);
  f("segmentation", "depth_extent_mm", g.depth_extent_mm);
  f("segmentation", "min_component_px", g.min_component_px);
  f("segmentation", "bottom_rows", g.bottom_rows);
  auto& t = s.tracking;
  f("tracking", "lost_surface_distance_mm", t.lost_surface_distance_mm);
  f("tracking", "min_points", t.min_points);
  f("tracking", "reinit_ik_iterations", t.reinit_ik_iterations);
}
}  // namespace

segmentation::HandRegionSettings CdoSettings::default_segmentation() {
  segmentation::HandRegionSettings s;
  s.strategy = segmentation::HandRegionStrategy::kNearestComponent;
  s.depth_extent_mm = 250;
  // A finger in front of the palm is often more than 15 mm nearer than the palm beside it: with
  // the shared default steps (15 mm) and specks (60 px) the nearest component was that finger alone
  // (~260 px) on a third of the synthetic sequence frames; 30 mm steps join it to the hand, and a
  // component under 1,000 px (a hand at about 1 m in a 320 x 240 frame) is passed over.
  s.depth_step_mm = 30;
  s.min_component_px = 1000;
  return s;
}

void CdoSettings::check(const std::string& who) const {
  solver.check(who.c_str());
  cloud.check(who.c_str());
  segmentation.check(who);
  if (!std::isfinite(tracking.lost_surface_distance_mm) || tracking.lost_surface_distance_mm <= 0 || tracking.lost_surface_distance_mm > 500)
    throw core::Error(fmt::format("{}: lost_surface_distance_mm must be in (0, 500], not {}", who, tracking.lost_surface_distance_mm));
  if (tracking.min_points < 1 || tracking.min_points > 100000)
    throw core::Error(fmt::format("{}: min_points must be in [1, 100000], not {}", who, tracking.min_points));
  if (tracking.reinit_ik_iterations < 1 || tracking.reinit_ik_iterations > 1000)
    throw core::Error(fmt::format("{}: reinit_ik_iterations must be in [1, 1000], not {}", who, tracking.reinit_ik_iterations));
}

nlohmann::json CdoSettings::to_json() const {
  nlohmann::json j;
  visit(*this, [&](const char* table, const char* key, const auto& value) { j[table][key] = value; });
  j["segmentation"]["strategy"] = segmentation::to_string(segmentation.strategy);
  return j;
}

CdoSettings CdoSettings::from_toml_file(const std::filesystem::path& path) {
  const toml::table t = core::parse_toml_file(path.string());
  CdoSettings s;
  std::map<std::string, core::TomlSetter> setters;
  visit(s, [&](const char* table, const char* key, auto& value) {
    using T = std::decay_t<decltype(value)>;
    const std::string name = fmt::format("{}.{}", table, key);
    if constexpr (std::is_same_v<T, bool>) setters[name] = core::toml_into::boolean(value);
    else if constexpr (std::is_integral_v<T>) setters[name] = core::toml_into::integer(value);
    else setters[name] = core::toml_into::real(value);
  });
  std::string strategy = segmentation::to_string(s.segmentation.strategy);
  setters["segmentation.strategy"] = core::toml_into::string(strategy);
  core::apply_toml_settings(t, path.string(), setters);
  s.segmentation.strategy = segmentation::hand_region_strategy(strategy);
  s.check(path.string());
  return s;
}

CdoSettings CdoSettings::from_json(const nlohmann::json& j, const std::string& who) {
  CdoSettings s;
  try {
    visit(s, [&](const char* table, const char* key, auto& value) {
      using T = std::decay_t<decltype(value)>;
      // Tracker files written before point_visible_surface existed pulled to the closest point.
      if (std::string_view(key) == "point_visible_surface" && !j.at(table).contains(key)) value = false;
      else value = j.at(table).at(key).get<T>();
    });
    s.segmentation.strategy = segmentation::hand_region_strategy(j.at("segmentation").at("strategy").get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: tracker settings: {}", who, e.what()));
  }
  s.check(who);
  return s;
}

}  // namespace hf::cdo
