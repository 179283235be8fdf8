#include "datasets/cvar_loader.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/label_text.hpp"
#include "datasets/uvd_joints.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>

namespace hf::datasets {

namespace fs = std::filesystem;

CvarDataset::CvarDataset(const fs::path& root, CvarOptions options) : root_(root), options_(std::move(options)) {
  if (!fs::is_directory(root_)) throw core::Error(fmt::format("{}: CVAR root is not a directory", root_.string()));
  if (options_.split != "all" && options_.split != "train" && options_.split != "test")
    throw core::Error(fmt::format("CVAR split '{}' is unknown (known: all, train, test)", options_.split));
  if (options_.fold_count < 2 || options_.fold < 0 || options_.fold >= options_.fold_count)
    throw core::Error(fmt::format("CVAR fold {} of {} is out of range", options_.fold, options_.fold_count));
  if (!options_.subset.empty() && options_.subset != "reference")
    throw core::Error(fmt::format("CVAR subset '{}' is unknown (known: reference)", options_.subset));
  encoding_.invalid_raw = {32001};
  encoding_.width_px = options_.camera.width_px;
  encoding_.height_px = options_.camera.height_px;
  encoding_.crop_extra_columns = true;

  if (options_.folders.empty()) {
    for (int k = 1; k <= 7; ++k)
      if (fs::is_regular_file(root_ / fmt::format("P{}", k) / "joint.txt")) folders_.push_back(fmt::format("P{}", k));
    if (folders_.empty()) throw core::Error(fmt::format("{}: no CVAR folder P1..P7 with a joint.txt", root_.string()));
  } else {
    folders_ = options_.folders;
  }

  std::vector<Entry> all;
  for (const std::string& folder : folders_) {
    const fs::path dir = root_ / folder;
    const fs::path joint_file = dir / "joint.txt";
    std::vector<CvarJointLabel> labels = parse_cvar_joints(read_text_file(joint_file), joint_file.string(), folder);
    std::map<std::string, CvarAnnotations> extra;
    auto read_if = [&](const char* name, auto&& consume) {
      const fs::path p = dir / name;
      if (fs::is_regular_file(p)) consume(read_text_file(p), p.string());
    };
    read_if("subset_files.txt", [&](const std::string& text, const std::string& file) {
      for (const std::string& n : parse_cvar_subset(text, file, folder)) extra[n].reference = true;
    });
    read_if("vis.txt", [&](const std::string& text, const std::string& file) {
      for (auto& [n, joints] : parse_cvar_visibility(text, file, folder)) extra[n].visible_joints = std::move(joints);
    });
    read_if("pb.txt", [&](const std::string& text, const std::string& file) {
      for (auto& [n, z] : parse_cvar_zorder(text, file, folder)) extra[n].z_order = std::move(z);
    });
    read_if("visible_fingertips.txt", [&](const std::string& text, const std::string& file) {
      for (const CvarFingertipVisibility& v : parse_cvar_fingertip_visibility(text, file, folder))
        extra[v.image_name].fingertip_visible = v.visible;
    });
    folder_counts_.push_back(labels.size());
    for (CvarJointLabel& l : labels) {
      Entry e{folder, std::move(l), {}};
      if (auto it = extra.find(e.label.image_name); it != extra.end()) e.annotations = it->second;
      all.push_back(std::move(e));
    }
  }

  const std::size_t n = all.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t fold = i * static_cast<std::size_t>(options_.fold_count) / std::max<std::size_t>(n, 1);
    const bool in_fold = fold == static_cast<std::size_t>(options_.fold);
    if (options_.split == "test" && !in_fold) continue;
    if (options_.split == "train" && in_fold) continue;
    if (options_.subset == "reference" && !all[i].annotations.reference) continue;
    frames_.push_back(std::move(all[i]));
  }
  if (!options_.labels_only && !frames_.empty() && !fs::is_regular_file(image_path(0)))
    throw core::Error(fmt::format("{}: depth image of the first label is missing (use labels-only to read labels alone)",
                            image_path(0).string()));
}

std::string CvarDataset::name() const {
  return options_.split == "all" ? "cvar" : fmt::format("cvar-fold{}-{}", options_.fold, options_.split);
}

std::size_t CvarDataset::folder_frame_count(const std::string& folder) const {
  const auto it = std::find(folders_.begin(), folders_.end(), folder);
  return it == folders_.end() ? 0 : folder_counts_[it - folders_.begin()];
}

const JointLayout& CvarDataset::layout() const { return benchmark_joints("cvar").layout; }

fs::path CvarDataset::image_path(std::size_t index) const {
  const Entry& e = frames_.at(index);
  return root_ / e.folder / e.label.image_name;
}

Frame CvarDataset::load(std::size_t index) const {
  if (index >= frames_.size()) throw core::Error(fmt::format("CVAR frame {} out of range ({} frames)", index, frames_.size()));
  const Entry& e = frames_[index];
  Frame f;
  const std::string& n = e.label.image_name;
  f.id = e.folder + "/" + n.substr(0, n.find('_'));
  f.sequence = e.folder;
  f.camera = options_.camera;
  f.layout = &layout();
  f.joints = joints_from_uvd(e.label.uvd, f.camera);
  if (!options_.labels_only) f.depth = read_depth_png(image_path(index), encoding_);
  return f;
}

}  // namespace hf::datasets
