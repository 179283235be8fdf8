#include "eval/predict/prediction_input.hpp"

#include "datasets/pack_list.hpp"

namespace hf::eval {

PredictionInput open_pack_input(const std::vector<std::filesystem::path>& packs) {
  auto list = std::make_unique<PackList>(packs);
  nlohmann::json identity = list->identity();
  return {std::move(list), "data", std::move(identity)};
}

PredictionInput open_dataset_input(std::string_view name, const std::filesystem::path& root, const DatasetOptions& options) {
  OpenedDataset opened = open_dataset(name, root, options);
  return {std::move(opened.source), "dataset", std::move(opened.config)};
}

}  // namespace hf::eval
