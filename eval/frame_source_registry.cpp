#include "eval/frame_source_registry.hpp"

#include "datasets/dataset_pack.hpp"

namespace hf::eval {

std::unique_ptr<FrameSource> open_frame_source(std::string_view dataset, const std::filesystem::path& root,
                                               std::string_view /*split*/) {
  if (dataset == "pack") return std::make_unique<DatasetPack>(root);
  return nullptr;
}

std::vector<std::string> frame_source_names() { return {"pack"}; }

}  // namespace hf::eval
