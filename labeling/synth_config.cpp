#include "labeling/synth_config.hpp"

#include "datasets/error.hpp"

#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <toml++/toml.h>
#include <variant>

namespace hf {

namespace {
static_assert(std::is_same_v<std::size_t, std::uint64_t>, "seed and counts share one integer field type");
using Field = std::variant<double*, int*, bool*, std::string*, std::size_t*, std::vector<std::string>*>;

void read_table(const toml::table& t, const std::map<std::string, Field>& fields, const std::string& where,
                const std::string& prefix) {
  for (const auto& [key, node] : t) {
    const std::string k(key.str());
    if (node.is_table() && prefix.empty()) continue;  // sections are read separately
    const auto it = fields.find(k);
    if (it == fields.end()) throw Error(fmt::format("{}: unknown setting '{}{}'", where, prefix, k));
    const std::string name = prefix + k;
    auto bad = [&](const char* type) { return Error(fmt::format("{}: '{}' must be {}", where, name, type)); };
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, double>) {
            if (auto v = node.value<double>()) *p = *v; else throw bad("a number");
          } else if constexpr (std::is_same_v<T, bool>) {
            if (auto v = node.value<bool>()) *p = *v; else throw bad("true or false");
          } else if constexpr (std::is_same_v<T, std::string>) {
            if (auto v = node.value<std::string>()) *p = *v; else throw bad("a string");
          } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            const toml::array* a = node.as_array();
            if (!a) throw bad("an array of strings");
            p->clear();
            for (const auto& e : *a) {
              if (auto v = e.value<std::string>()) p->push_back(*v); else throw bad("an array of strings");
            }
          } else {
            auto v = node.value<std::int64_t>();
            if (!v || *v < 0) throw bad("a non-negative integer");
            *p = static_cast<T>(*v);
          }
        },
        it->second);
  }
}
}  // namespace

SynthSettings parse_synth_config(std::string_view text, const std::string& where) {
  toml::table root;
  try {
    root = toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}: {}", where, e.source().begin.line, e.description()));
  }
  SynthSettings s;
  read_table(root, {{"camera", &s.camera}, {"frames", &s.frames}, {"seed", &s.seed}, {"forearm", &s.forearm}}, where, "");
  for (const auto& [key, node] : root)
    if (node.is_table() && key.str() != "sampler" && key.str() != "noise" && key.str() != "scene")
      throw Error(fmt::format("{}: unknown section [{}] (known: sampler, noise, scene)", where, key.str()));
  if (const toml::table* t = root["sampler"].as_table()) {
    PoseSamplerSettings& p = s.sampler;
    read_table(*t,
               {{"uniform_fraction", &p.uniform_fraction}, {"natural_fraction", &p.natural_fraction},
                {"gesture_fraction", &p.gesture_fraction}, {"gestures", &p.gestures},
                {"gesture_jitter_deg", &p.gesture_jitter_deg}, {"natural_finger_sigma", &p.natural_finger_sigma},
                {"natural_finger_correlation", &p.natural_finger_correlation},
                {"natural_joint_sigma_deg", &p.natural_joint_sigma_deg}, {"roll_range_deg", &p.roll_range_deg},
                {"roll_step_deg", &p.roll_step_deg}, {"pitch_range_deg", &p.pitch_range_deg},
                {"yaw_range_deg", &p.yaw_range_deg}, {"scale_min", &p.scale_min}, {"scale_max", &p.scale_max},
                {"bone_scale_sigma", &p.bone_scale_sigma}, {"distance_min_mm", &p.distance_min_mm},
                {"distance_max_mm", &p.distance_max_mm}, {"centre_fraction", &p.centre_fraction}},
               where, "sampler.");
  }
  if (const toml::table* t = root["noise"].as_table()) {
    // The model's preset first, then the explicit settings over it.
    std::string model = (*t)["model"].value_or(std::string(default_noise_model(camera_preset(s.camera))));
    try {
      s.noise = DepthNoiseSettings::preset(model);
    } catch (const Error& e) {
      throw Error(fmt::format("{}: noise.model: {}", where, e.what()));
    }
    DepthNoiseSettings& n = s.noise;
    read_table(*t,
               {{"model", &n.model}, {"sigma_base_mm", &n.sigma_base_mm}, {"sigma_quadratic_mm", &n.sigma_quadratic_mm},
                {"quantisation_mm", &n.quantisation_mm}, {"disparity_step_px", &n.disparity_step_px},
                {"baseline_mm", &n.baseline_mm}, {"grazing_angle_deg", &n.grazing_angle_deg},
                {"grazing_drop_probability", &n.grazing_drop_probability}, {"edge_jump_mm", &n.edge_jump_mm},
                {"edge_drop_probability", &n.edge_drop_probability},
                {"flying_pixel_probability", &n.flying_pixel_probability},
                {"flying_pixel_spread_mm", &n.flying_pixel_spread_mm}, {"dropout_probability", &n.dropout_probability}},
               where, "noise.");
  }
  if (const toml::table* t = root["scene"].as_table()) {
    SceneSettings& c = s.scene;
    read_table(*t,
               {{"plane", &c.plane}, {"plane_probability", &c.plane_probability}, {"table_tilt_deg", &c.table_tilt_deg},
                {"wall_tilt_deg", &c.wall_tilt_deg}, {"plane_gap_mm", &c.plane_gap_mm},
                {"distractor_count", &c.distractor_count}, {"distractor_radius_min_mm", &c.distractor_radius_min_mm},
                {"distractor_radius_max_mm", &c.distractor_radius_max_mm},
                {"distractor_depth_min_mm", &c.distractor_depth_min_mm},
                {"distractor_depth_max_mm", &c.distractor_depth_max_mm}},
               where, "scene.");
  }
  try {
    s.validate();
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", where, e.what()));
  }
  return s;
}

SynthSettings load_synth_config(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open the configuration file", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_synth_config(ss.str(), path.string());
}

}  // namespace hf
