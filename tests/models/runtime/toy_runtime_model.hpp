#pragma once
// A small hand-part forest trained on the toy packs (tests/models/forest/toy_hand_pack.hpp), saved
// as an HDF5 model file and exported to a runtime file: what the runtime tests compare.
#include "models/runtime/export/hand_part_forest_export.hpp"

#include <filesystem>

namespace hf::runtime::testing {

struct ToyRuntimeModel {
  std::filesystem::path pack, model, runtime;
};

// Writes <dir>/toy_test_pack.h5 (4 frames), <dir>/toy_rdf.h5 and <dir>/toy_rdf.hfrt, exported with
// `settings` (hf-export's labelling flags).
ToyRuntimeModel write_toy_runtime_model(const std::filesystem::path& dir, const ForestExportSettings& settings = {});

}  // namespace hf::runtime::testing
