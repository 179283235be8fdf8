#include "labeling/synth_config.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/setting_limits.hpp"
#include "datasets/physical_limits.hpp"
#include "datasets/core/toml_settings.hpp"

#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <toml++/toml.h>
#include <limits>

namespace hf::labeling {

SynthSettings parse_synth_config(std::string_view text, const std::string& where) {
  toml::table root;
  try {
    root = toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    throw core::Error(fmt::format("{}:{}: {}", where, e.source().begin.line, e.description()));
  }
  SynthSettings s;
  // The noise model's preset first (for the camera given in the file, or the default), then every
  // explicit setting over it.
  if (const auto camera = root["camera"].value<std::string>()) s.camera = *camera;
  if (const toml::table* noise = root["noise"].as_table()) {
    const std::string model = (*noise)["model"].value_or(std::string(default_noise_model(datasets::camera_preset(s.camera))));
    try {
      s.noise = DepthNoiseSettings::preset(model);
    } catch (const core::Error& e) {
      throw core::Error(fmt::format("{}:{}: setting 'noise.model': {}", where, (*noise)["model"].node() ? (*noise)["model"].node()->source().begin.line : 0, e.what()));
    }
  }
  PoseSamplerSettings& p = s.sampler;
  DepthNoiseSettings& n = s.noise;
  SceneSettings& c = s.scene;
  SequenceSettings& q = s.sequence;
  using namespace core::toml_into;
  const std::map<std::string, core::TomlSetter> setters = {
      {"camera", string(s.camera)},
      {"frames", integer(s.frames, 1, static_cast<long long>(core::kMaxFrames))},
      {"seed", integer(s.seed, 0, static_cast<long long>(core::kMaxSeed))},
      {"forearm", boolean(s.forearm)},
      {"pack_encoder", [&s](const toml::node& node, const std::string& at) {
         const auto name = node.value<std::string>();
         if (!name || (*name != "run-length" && *name != "libdeflate")) wrong_type(at, "\"run-length\" or \"libdeflate\"");
         s.pack_encoder = datasets::chunk_encoder_from_name(*name);
       }},
      {"sampler.uniform_fraction", real(p.uniform_fraction, 0, 1e6)},
      {"sampler.natural_fraction", real(p.natural_fraction, 0, 1e6)},
      {"sampler.gesture_fraction", real(p.gesture_fraction, 0, 1e6)},
      {"sampler.gestures", strings(p.gestures)},
      {"sampler.gesture_jitter_deg", real(p.gesture_jitter_deg, 0, 180)},
      {"sampler.natural_finger_sigma", real(p.natural_finger_sigma, 0, 10)},
      {"sampler.natural_finger_correlation", real(p.natural_finger_correlation, 0, 1)},
      {"sampler.natural_joint_sigma_deg", real(p.natural_joint_sigma_deg, 0, 180)},
      {"sampler.roll_range_deg", real(p.roll_range_deg, 0, 180)},
      {"sampler.roll_step_deg", real(p.roll_step_deg, 0, 360)},
      {"sampler.pitch_range_deg", real(p.pitch_range_deg, 0, 180)},
      {"sampler.yaw_range_deg", real(p.yaw_range_deg, 0, 180)},
      {"sampler.scale_min", real(p.scale_min, 0, 10, true)},
      {"sampler.scale_max", real(p.scale_max, 0, 10, true)},
      {"sampler.bone_scale_sigma", real(p.bone_scale_sigma, 0, 1)},
      {"sampler.distance_min_mm", real(p.distance_min_mm, 0, datasets::kMaxDepthMm)},
      {"sampler.distance_max_mm", real(p.distance_max_mm, 0, datasets::kMaxDepthMm)},
      {"sampler.centre_fraction", real(p.centre_fraction, 0, 1)},
      {"sequence.frames_per_sequence", integer(q.frames_per_sequence, 0, static_cast<long long>(core::kMaxFrames))},
      {"sequence.keyframe_interval", integer(q.keyframe_interval, 1, 100000)},
      {"sequence.keyframe_step", real(q.keyframe_step, 0, 1, true)},
      {"sequence.exit_probability", real(q.exit_probability, 0, 1)},
      {"sequence.exit_frames", integer(q.exit_frames, 1, 100000)},
      {"sequence.exit_transition_frames", integer(q.exit_transition_frames, 1, 100000)},
      {"sequence.exit_margin_mm", real(q.exit_margin_mm, 0, 10000)},
      {"noise.model", string(n.model)},
      {"noise.sigma_base_mm", real(n.sigma_base_mm, 0, 1000)},
      {"noise.sigma_quadratic_mm", real(n.sigma_quadratic_mm, 0, 1000)},
      {"noise.quantisation_mm", real(n.quantisation_mm, 0, 1000)},
      {"noise.disparity_step_px", real(n.disparity_step_px, 0, 100)},
      {"noise.baseline_mm", real(n.baseline_mm, 0, 10000, true)},
      {"noise.grazing_angle_deg", real(n.grazing_angle_deg, 0, 90, true)},
      {"noise.grazing_drop_probability", real(n.grazing_drop_probability, 0, 1)},
      {"noise.edge_jump_mm", real(n.edge_jump_mm, 0, datasets::kMaxDepthMm, true)},
      {"noise.edge_drop_probability", real(n.edge_drop_probability, 0, 1)},
      {"noise.flying_pixel_probability", real(n.flying_pixel_probability, 0, 1)},
      {"noise.flying_pixel_spread_mm", real(n.flying_pixel_spread_mm, 0, 1000)},
      {"noise.dropout_probability", real(n.dropout_probability, 0, 1)},
      {"scene.plane", string(c.plane)},
      {"scene.plane_probability", real(c.plane_probability, 0, 1)},
      {"scene.table_tilt_deg", real(c.table_tilt_deg, -90, 90)},
      {"scene.wall_tilt_deg", real(c.wall_tilt_deg, -90, 90)},
      {"scene.plane_gap_mm", real(c.plane_gap_mm, 0, 1000)},
      {"scene.distractor_count", integer(c.distractor_count, 0, 64)},
      {"scene.distractor_radius_min_mm", real(c.distractor_radius_min_mm, 0, 1000, true)},
      {"scene.distractor_radius_max_mm", real(c.distractor_radius_max_mm, 0, 1000, true)},
      {"scene.distractor_depth_min_mm", real(c.distractor_depth_min_mm, 0, datasets::kMaxDepthMm, true)},
      {"scene.distractor_depth_max_mm", real(c.distractor_depth_max_mm, 0, datasets::kMaxDepthMm, true)},
  };
  core::apply_toml_settings(root, where, setters);
  try {
    s.validate();
  } catch (const core::Error& e) {
    throw core::Error(fmt::format("{}: {}", where, e.what()));
  }
  return s;
}

SynthSettings load_synth_config(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::Error(fmt::format("{}: cannot open the configuration file", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_synth_config(ss.str(), path.string());
}

}  // namespace hf::labeling
