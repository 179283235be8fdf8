#include "eval/benchmark_preset.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace hf::eval {

namespace fs = std::filesystem;

const BenchmarkPreset& benchmark_preset(std::string_view name) {
  static const std::vector<BenchmarkPreset> presets = {
      {"icvl", icvl_camera(), "icvl",
       {{"test_seq_1.txt", "Testing/test_seq_1.txt"}, {"test_seq_2.txt", "Testing/test_seq_2.txt"}}},
      {"nyu", nyu_camera(), "nyu14", {}},
      {"cvar", cvar_camera(), "cvar", {}},
      {"dexter1", dexter1_camera(), "dexter1", {}},
  };
  for (const BenchmarkPreset& p : presets)
    if (p.name == name) return p;
  throw Error(fmt::format("unknown dataset '{}' (known: {})", name, fmt::join(benchmark_preset_names(), ", ")));
}

std::vector<std::string> benchmark_preset_names() { return {"icvl", "nyu", "cvar", "dexter1"}; }

std::vector<fs::path> label_files_under(const BenchmarkPreset& preset, const fs::path& root) {
  std::vector<fs::path> out;
  if (preset.name == "cvar") {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(root, ec))
      if (entry.is_directory() && entry.path().filename().string().starts_with("P") &&
          fs::exists(entry.path() / "joint.txt"))
        out.push_back(entry.path() / "joint.txt");
    std::sort(out.begin(), out.end());
    return out;
  }
  for (const auto& alternatives : preset.test_label_files)
    for (const std::string& rel : alternatives)
      if (fs::exists(root / rel)) {
        out.push_back(root / rel);
        break;
      }
  return out;
}

}  // namespace hf::eval
