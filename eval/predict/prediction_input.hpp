#pragma once
// The frames hf-predict runs a Predictor over: dataset packs (--data, read as one source in the
// order given), or a dataset root read by its own loader (--dataset NAME --root DIR, through
// open_dataset), with what identifies them in the provenance of the outputs.
#include "datasets/dataset_registry.hpp"
#include "datasets/frame.hpp"

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace hf::predict {

struct PredictionInput {
  std::unique_ptr<datasets::FrameSource> source;
  std::string identity_key;  // its key in the provenance config: "data" (packs) or "dataset" (a loader)
  nlohmann::json identity;   // PackList::identity() or the loader's effective configuration
};

// Throws hf::core::Error for no packs, a pack that cannot be read, or packs of different camera or layout.
PredictionInput open_pack_input(const std::vector<std::filesystem::path>& packs);
// Throws hf::core::Error for an unknown dataset name or a dataset that cannot be opened.
PredictionInput open_dataset_input(std::string_view name, const std::filesystem::path& root, const datasets::DatasetOptions& options);

}  // namespace hf::predict
