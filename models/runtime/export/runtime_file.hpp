#pragma once
// Assembles a runtime file (docs/runtime_format.md): the 104-byte header with the training
// camera, the section table, the provenance JSON and the sections, each starting 8-byte aligned.
// The layout constants are the reader's own (models/runtime/handforge_runtime.hpp), so the writer
// and the reader cannot disagree on them.
#include "models/runtime/handforge_runtime.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hf::runtime {

struct RuntimeSection {
  hfrt::Section kind;
  std::string bytes;
};

struct RuntimeTrainingCamera {
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  std::uint32_t width_px = 0, height_px = 0;
  bool y_up = false;
};

// The whole file. Same arguments, same bytes.
std::string assemble_runtime_file(std::uint32_t model_kind, const std::optional<RuntimeTrainingCamera>& camera,
                                  const std::string& provenance_json, const std::vector<RuntimeSection>& sections);

}  // namespace hf::runtime
