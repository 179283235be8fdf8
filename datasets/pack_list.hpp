#pragma once
// Several dataset packs read as one frame source, in the order given (e.g. CVAR P1, P3 and P4
// relabelled into three packs and trained on together). All packs must share camera and joint
// layout.
#include "datasets/dataset_pack.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace hf::datasets {

class PackList : public FrameSource {
 public:
  // Throws hf::core::Error naming the first pack whose camera or joint layout differs from the first.
  explicit PackList(const std::vector<std::filesystem::path>& paths);
  std::size_t size() const override { return total_; }
  Frame load(std::size_t index) const override;
  const JointLayout& layout() const override { return packs_.front()->layout(); }
  Camera camera() const override { return packs_.front()->camera(); }
  std::string name() const override;
  const std::vector<std::unique_ptr<DatasetPack>>& packs() const { return packs_; }
  // {"packs": [{"path", "frames", "tool", "seed", "git_revision"}...], "frames"}
  nlohmann::json identity() const;

 private:
  std::vector<std::unique_ptr<DatasetPack>> packs_;
  std::vector<std::size_t> first_;
  std::size_t total_ = 0;
};

}  // namespace hf::datasets
