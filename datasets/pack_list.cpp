#include "datasets/pack_list.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace hf::datasets {

PackList::PackList(const std::vector<std::filesystem::path>& paths) {
  if (paths.empty()) throw core::Error("no dataset pack given (--data)");
  for (const auto& p : paths) {
    packs_.push_back(std::make_unique<DatasetPack>(p));
    const DatasetPack& k = *packs_.back();
    if (!(k.camera() == packs_.front()->camera()))
      throw core::Error(fmt::format("{}: camera '{}' differs from '{}' of {}", p.string(), k.camera().name,
                              packs_.front()->camera().name, paths.front().string()));
    if (!(k.layout() == packs_.front()->layout()))
      throw core::Error(fmt::format("{}: joint layout '{}' differs from '{}' of {}", p.string(), k.layout().name(),
                              packs_.front()->layout().name(), paths.front().string()));
    first_.push_back(total_);
    total_ += k.size();
  }
}

Frame PackList::load(std::size_t index) const {
  if (index >= total_) throw core::Error(fmt::format("{}: frame {} out of range ({} frames)", name(), index, total_));
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(first_.begin(), first_.end(), index) - first_.begin()) - 1;
  return packs_[k]->load(index - first_[k]);
}

std::string PackList::name() const {
  std::string n;
  for (const auto& p : packs_) {
    if (!n.empty()) n += '+';
    n += p->path().string();
  }
  return n;
}

nlohmann::json PackList::identity() const {
  nlohmann::json j;
  j["frames"] = total_;
  j["packs"] = nlohmann::json::array();
  for (const auto& p : packs_) {
    const core::Provenance& pr = p->header().provenance;
    j["packs"].push_back({{"path", p->path().string()}, {"frames", p->size()}, {"tool", pr.tool}, {"seed", pr.seed},
                          {"git_revision", pr.git_revision}, {"camera", p->camera().name}, {"joint_layout", p->layout().name()}});
  }
  return j;
}

}  // namespace hf::datasets
