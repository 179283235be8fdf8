#include "models/fingertip/fingertip_settings.hpp"

#include "datasets/core/error.hpp"
#include "datasets/physical_limits.hpp"

#include "datasets/core/toml_settings.hpp"

#include <fmt/format.h>
#include <limits>
#include <map>
#include <string_view>
#include <toml++/toml.h>

namespace hf::fingertip {

namespace {

// One table of settings as (name, pointer) pairs, so that to_json and from_json cannot disagree.
template <typename F>
void visit(EstimatorSettings& s, F&& f) {
  auto& p = s.planes;
  f("planes", "enabled", p.enabled);
  f("planes", "normal_method", p.normal_method);
  f("planes", "normal_step_px", p.normal_step_px);
  f("planes", "grid_step_px", p.grid_step_px);
  f("planes", "max_depth_jump_mm", p.max_depth_jump_mm);
  f("planes", "normal_similarity_min", p.normal_similarity_min);
  f("planes", "region_max_offset_mm", p.region_max_offset_mm);
  f("planes", "min_plane_area_m2", p.min_plane_area_m2);
  f("planes", "max_fit_rms_mm", p.max_fit_rms_mm);
  f("planes", "removal_distance_mm", p.removal_distance_mm);
  auto& b = s.blobs;
  f("blobs", "seed_rows_px", b.seed_rows_px);
  f("blobs", "max_depth_jump_mm", b.max_depth_jump_mm);
  f("blobs", "max_depth_mm", b.max_depth_mm);
  f("blobs", "min_area_m2", b.min_area_m2);
  f("blobs", "max_area_m2", b.max_area_m2);
  f("blobs", "max_arm_length_mm", b.max_arm_length_mm);
  f("blobs", "far_end_candidates", b.far_end_candidates);
  f("blobs", "max_cluster_area_m2", b.max_cluster_area_m2);
  f("blobs", "min_far_end_geodesic_fraction", b.min_far_end_geodesic_fraction);
  f("blobs", "min_pixels", b.min_pixels);
  auto& c = s.classifier;
  f("classifier", "ray_count", c.ray_count);
  f("classifier", "ray_step_deg", c.ray_step_deg);
  f("classifier", "confidence_threshold", c.confidence_threshold);
  auto& h = s.choice;
  f("choice", "use_cues", h.use_cues);
  f("choice", "min_palm_radius_mm", h.min_palm_radius_mm);
  f("choice", "max_palm_radius_mm", h.max_palm_radius_mm);
  f("choice", "min_base_width_mm", h.min_base_width_mm);
  f("choice", "max_base_width_mm", h.max_base_width_mm);
  f("choice", "nearness_weight", h.nearness_weight);
  f("choice", "prior_weight", h.prior_weight);
  f("choice", "prior_gate_mm", h.prior_gate_mm);
  auto& w = s.wrist;
  f("wrist", "wrist_distance_mm", w.wrist_distance_mm);
  f("wrist", "bottom_margin_px", w.bottom_margin_px);
  auto& t = s.fingertips;
  f("fingertips", "median_window_px", t.median_window_px);
  f("fingertips", "min_finger_length_mm", t.min_finger_length_mm);
  f("fingertips", "max_finger_length_mm", t.max_finger_length_mm);
  f("fingertips", "min_defect_to_palm_mm", t.min_defect_to_palm_mm);
  f("fingertips", "max_defect_to_palm_mm", t.max_defect_to_palm_mm);
  f("fingertips", "max_tip_slope_deg", t.max_tip_slope_deg);
  f("fingertips", "max_defect_angle_deg", t.max_defect_angle_deg);
  f("fingertips", "local_curvature_mm", t.local_curvature_mm);
  f("fingertips", "max_local_angle_deg", t.max_local_angle_deg);
  f("fingertips", "nonlocal_curvature_mm", t.nonlocal_curvature_mm);
  f("fingertips", "max_nonlocal_angle_deg", t.max_nonlocal_angle_deg);
  f("fingertips", "min_tip_to_palm_ratio", t.min_tip_to_palm_ratio);
  f("fingertips", "min_angle_from_arm_deg", t.min_angle_from_arm_deg);
  f("fingertips", "refine_arc_mm", t.refine_arc_mm);
  f("fingertips", "curvature_candidates", t.curvature_candidates);
  f("fingertips", "max_curvature_peak_angle_deg", t.max_curvature_peak_angle_deg);
  f("fingertips", "curvature_peak_arc_mm", t.curvature_peak_arc_mm);
  f("fingertips", "valley_hysteresis_mm", t.valley_hysteresis_mm);
  f("fingertips", "merge_distance_mm", t.merge_distance_mm);
  f("fingertips", "tip_inset_mm", t.tip_inset_mm);
  f("fingertips", "finger_radius_mm", t.finger_radius_mm);
  f("fingertips", "tip_depth_disc_px", t.tip_depth_disc_px);
  f("fingertips", "one_finger_curvature_mm", t.one_finger_curvature_mm);
  f("fingertips", "one_finger_max_angle_deg", t.one_finger_max_angle_deg);
  f("fingertips", "one_finger_width_arc_mm", t.one_finger_width_arc_mm);
  f("fingertips", "one_finger_min_width_mm", t.one_finger_min_width_mm);
  f("fingertips", "one_finger_max_width_mm", t.one_finger_max_width_mm);
  f("fingertips", "max_fingertips", t.max_fingertips);
  auto& k = s.tracker;
  f("tracker", "gate_distance_mm", k.gate_distance_mm);
  f("tracker", "max_missed_frames", k.max_missed_frames);
}

struct SettingRange {
  double lo, hi;
};

// Every number of the estimator is a length, an angle, an area, a pixel count, a share or a count,
// none of them negative; the unit in the key's name bounds it: lengths within the sensor's depth
// range, angles within a turn, areas within 100 m^2 (a wall at 10 m), pixels within an image side,
// shares and cosines within [0, 1], ratios and counts within what one frame can hold.
SettingRange range_of(std::string_view key) {
  const auto ends = [&](std::string_view suffix) { return key.ends_with(suffix); };
  if (ends("_mm")) return {0, datasets::kMaxDepthMm};
  if (ends("_deg")) return {0, 360};
  if (ends("_m2")) return {0, 100};
  if (ends("_px")) return {0, datasets::kMaxImageSidePx};
  if (ends("_min") || ends("_fraction") || ends("_threshold")) return {0, 1};
  if (ends("_weight")) return {0, 10};  // score terms beside a confidence in [0, 1]
  if (key == "ray_count") return {1, 360};
  return {0, 1e6};  // ratios and counts
}

// The checks every source of settings (a TOML file, a model file's JSON) passes through.
void validate(const EstimatorSettings& s, const std::string& where) {
  EstimatorSettings copy = s;
  visit(copy, [&](const char* table, const char* key, auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double>) {
      const SettingRange r = range_of(key);
      if (!(value >= r.lo && value <= r.hi))
        throw core::Error(fmt::format("{}: setting '{}.{}' must be in [{}, {}], not {}", where, table, key, r.lo, r.hi, value));
    }
  });
  if (s.planes.normal_method != "cross" && s.planes.normal_method != "pcl_integral")
    throw core::Error(fmt::format("{}: planes.normal_method must be \"cross\" or \"pcl_integral\", not \"{}\"", where,
                            s.planes.normal_method));
  if (s.planes.grid_step_px < 1 || s.planes.normal_step_px < 1)
    throw core::Error(fmt::format("{}: planes.grid_step_px and planes.normal_step_px must be >= 1", where));
  if (s.fingertips.median_window_px < 1 || s.fingertips.median_window_px % 2 == 0)
    throw core::Error(fmt::format("{}: fingertips.median_window_px must be odd and >= 1", where));
  if (s.fingertips.tip_depth_disc_px < 0 || s.fingertips.tip_depth_disc_px > 6)
    throw core::Error(fmt::format("{}: fingertips.tip_depth_disc_px must be within 0-6, not {}", where,
                            s.fingertips.tip_depth_disc_px));
  if (s.classifier.ray_count < 1) throw core::Error(fmt::format("{}: classifier.ray_count must be >= 1", where));
  if (s.blobs.far_end_candidates < 1)
    throw core::Error(fmt::format("{}: blobs.far_end_candidates must be >= 1", where));
  if (s.choice.min_palm_radius_mm > s.choice.max_palm_radius_mm)
    throw core::Error(fmt::format("{}: choice.min_palm_radius_mm exceeds choice.max_palm_radius_mm", where));
  if (s.choice.min_base_width_mm > s.choice.max_base_width_mm)
    throw core::Error(fmt::format("{}: choice.min_base_width_mm exceeds choice.max_base_width_mm", where));
  if (s.blobs.min_area_m2 > s.blobs.max_area_m2)
    throw core::Error(fmt::format("{}: blobs.min_area_m2 exceeds blobs.max_area_m2", where));
}

}  // namespace

nlohmann::json EstimatorSettings::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  EstimatorSettings copy = *this;
  visit(copy, [&](const char* table, const char* key, auto& value) { j[table][key] = value; });
  return j;
}

EstimatorSettings EstimatorSettings::from_json(const nlohmann::json& j, const std::string& where) {
  EstimatorSettings s;
  if (!j.is_object()) throw core::Error(fmt::format("{}: settings must be a table", where));
  std::size_t known = 0;
  visit(s, [&](const char* table, const char* key, auto& value) {
    if (!j.contains(table) || !j[table].contains(key)) return;
    ++known;
    const auto& v = j[table][key];
    using T = std::decay_t<decltype(value)>;
    const std::string name = fmt::format("{}.{}", table, key);
    if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) throw core::Error(fmt::format("{}: {} must be true or false", where, name));
      value = v.get<bool>();
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!v.is_string()) throw core::Error(fmt::format("{}: {} must be a string", where, name));
      value = v.get<std::string>();
    } else if constexpr (std::is_same_v<T, int>) {
      if (!v.is_number_integer()) throw core::Error(fmt::format("{}: {} must be an integer", where, name));
      value = v.get<int>();
    } else {
      if (!v.is_number()) throw core::Error(fmt::format("{}: {} must be a number", where, name));
      value = v.get<double>();
    }
  });
  std::size_t given = 0;
  for (auto& [table, entries] : j.items()) {
    if (!entries.is_object()) throw core::Error(fmt::format("{}: '{}' must be a table of settings", where, table));
    given += entries.size();
  }
  if (given != known) {
    // Name the first unknown key.
    const nlohmann::json defaults = EstimatorSettings{}.to_json();
    for (auto& [table, entries] : j.items())
      for (auto& [key, _] : entries.items())
        if (!defaults.contains(table) || !defaults[table].contains(key))
          throw core::Error(fmt::format("{}: unknown setting {}.{}", where, table, key));
  }
  validate(s, where);
  return s;
}

EstimatorSettings EstimatorSettings::from_toml_file(const std::filesystem::path& path) {
  const toml::table t = core::parse_toml_file(path.string());
  // The same (table, key, value) list as to_json/from_json, as typed setters for the shared walker:
  // errors name the file, the line and the dotted setting.
  EstimatorSettings s;
  std::map<std::string, core::TomlSetter> setters;
  visit(s, [&](const char* table, const char* key, auto& value) {
    using T = std::decay_t<decltype(value)>;
    const std::string name = fmt::format("{}.{}", table, key);
    if constexpr (std::is_same_v<T, bool>) setters[name] = core::toml_into::boolean(value);
    else if constexpr (std::is_same_v<T, std::string>) setters[name] = core::toml_into::string(value);
    else if constexpr (std::is_same_v<T, int>)
      setters[name] = core::toml_into::integer(value, static_cast<long long>(range_of(key).lo), static_cast<long long>(range_of(key).hi));
    else setters[name] = core::toml_into::real(value, range_of(key).lo, range_of(key).hi);
  });
  core::apply_toml_settings(t, path.string(), setters);
  validate(s, path.string());
  return s;
}

}  // namespace hf::fingertip
