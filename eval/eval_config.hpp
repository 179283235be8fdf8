#pragma once
// Every setting of an hf-eval run. A TOML file holds them (eval/eval_example.toml documents each
// key); command-line flags override it; the effective configuration is written into every output.
#include "eval/method_spec.hpp"
#include "eval/thresholds.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hf::eval {

inline constexpr int kMaxWorstFrames = 100;

// A visible fingertip counts as detected within this radius, (0, 200] mm: beyond, the circle holds
// the whole hand and detection means nothing.
inline constexpr double kMaxFingertipRadiusMm = 200.0;

struct EvalConfig {
  std::string dataset = "icvl";               // benchmark preset: camera, joint set, label files
  std::vector<std::filesystem::path> gt;      // label files, dataset roots or dataset packs
  std::string split;                          // for a dataset root; "" = the loader's default
  std::vector<MethodSpec> methods;
  std::filesystem::path out;                  // output folder
  std::optional<FrameRangeSpec> frames;       // ground-truth frames for methods without their own
  ThresholdRange thresholds;
  std::vector<std::string> joints;            // subset by name; "fingertips" expands to the five tips
  double fingertip_radius_mm = 15.0;
  std::vector<std::filesystem::path> visibility;  // visible_fingertips.txt files (CVAR)
  bool plots = true;
  int worst_frames = 6;                       // per method, drawn for the figures and the report; 0..kMaxWorstFrames
  bool html = true;

  nlohmann::json to_json() const;
};

// Reads a TOML configuration; relative paths are taken from the file's folder. Throws hf::core::Error
// naming the file and the key for an unknown key or a value of the wrong type.
EvalConfig read_eval_config(const std::filesystem::path& path);

}  // namespace hf::eval
