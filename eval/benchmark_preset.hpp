#pragma once
// What hf-eval needs to know about a benchmark to read its community-format files: the camera
// that lifts uvd to xyz, the joint set the label and prediction files hold (NYU's files hold the
// 14 evaluation joints, ICVL's all 16, CVAR's 21 in MSRA order), and where the test labels sit
// under a dataset root.
#include "datasets/camera.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hf::eval {

struct BenchmarkPreset {
  std::string name;
  Camera camera;
  std::string joint_set;  // of the label and prediction files (datasets/benchmark_layouts.hpp)
  // Label files of the test split relative to a dataset root, in the order published prediction
  // files list their frames; each entry lists alternatives, the first that exists is used. CVAR's
  // per-folder files are found by label_files_under(); NYU's test labels are joint_data.mat, read
  // by its loader, so a NYU label text file is given as a file.
  std::vector<std::vector<std::string>> test_label_files;
};

// icvl, nyu, cvar, dexter1. Throws hf::Error naming the unknown preset and the known ones.
const BenchmarkPreset& benchmark_preset(std::string_view name);
std::vector<std::string> benchmark_preset_names();

// The test label files under `root` for `preset` (CVAR: every <root>/P*/joint.txt, sorted);
// empty when none is found.
std::vector<std::filesystem::path> label_files_under(const BenchmarkPreset& preset, const std::filesystem::path& root);

}  // namespace hf::eval
