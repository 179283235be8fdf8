#pragma once
// The TOML configuration of `hf-label synth`: every sampler, noise and scene setting, under the
// names of the settings structs.
//
//   camera = "icvl"        frames = 1000        seed = 1        forearm = true
//   [sampler]  uniform_fraction, natural_fraction, gesture_fraction, gestures = [...],
//              gesture_jitter_deg, natural_finger_sigma, natural_finger_correlation,
//              natural_joint_sigma_deg, roll_range_deg, roll_step_deg, pitch_range_deg, yaw_range_deg,
//              scale_min, scale_max, bone_scale_sigma, distance_min_mm, distance_max_mm, centre_fraction
//   [noise]    model (tof | structured_light | none; its preset fills the rest), sigma_base_mm, ...
//   [scene]    plane (none | table | wall), plane_probability, table_tilt_deg, wall_tilt_deg,
//              plane_gap_mm, distractor_count, distractor_radius_{min,max}_mm, distractor_depth_{min,max}_mm
// An unknown key or a value of the wrong type is an hf::core::Error naming the file and the key.
#include "labeling/synthetic_frames.hpp"

#include <filesystem>

namespace hf::labeling {

SynthSettings load_synth_config(const std::filesystem::path& path);
SynthSettings parse_synth_config(std::string_view toml_text, const std::string& source_name);

}  // namespace hf::labeling
