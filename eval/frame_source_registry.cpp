#include "eval/frame_source_registry.hpp"

#include "datasets/dataset_registry.hpp"

#include <algorithm>

namespace hf::eval {

OpenedGroundTruth open_frame_source(std::string_view dataset, const std::filesystem::path& root,
                                    std::string_view split) {
  const std::vector<std::string> names = dataset_names();
  if (std::find(names.begin(), names.end(), dataset) == names.end()) return {};
  DatasetOptions options;
  // A pack is read whole; the loaders take the split and need no depth images for evaluation.
  if (dataset != "pack") {
    options.split = std::string(split);
    options.labels_only = true;
  }
  OpenedDataset opened = open_dataset(dataset, root, options);
  return {std::move(opened.source), std::move(opened.config), std::move(opened.notes)};
}

std::vector<std::string> frame_source_names() { return dataset_names(); }

}  // namespace hf::eval
