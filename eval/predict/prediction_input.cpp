#include "eval/predict/prediction_input.hpp"

#include "datasets/pack_list.hpp"

namespace hf::predict {

PredictionInput open_pack_input(const std::vector<std::filesystem::path>& packs) {
  auto list = std::make_unique<datasets::PackList>(packs);
  nlohmann::json identity = list->identity();
  return {std::move(list), "data", std::move(identity)};
}

PredictionInput open_dataset_input(std::string_view name, const std::filesystem::path& root, const datasets::DatasetOptions& options) {
  datasets::OpenedDataset opened = datasets::open_dataset(name, root, options);
  return {std::move(opened.source), "dataset", std::move(opened.config)};
}

}  // namespace hf::predict
