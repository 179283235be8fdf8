#include "datasets/icvl_loader.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/uvd_joints.hpp"

#include <fmt/format.h>

namespace hf::datasets {

namespace fs = std::filesystem;

namespace {
fs::path first_existing(const std::vector<fs::path>& candidates) {
  for (const fs::path& p : candidates)
    if (fs::is_regular_file(p)) return p;
  return candidates.front();  // read_text_file then names the preferred location
}
}  // namespace

IcvlDataset::IcvlDataset(const fs::path& root, IcvlOptions options) : root_(root), options_(std::move(options)) {
  if (!fs::is_directory(root_)) throw core::Error(fmt::format("{}: ICVL root is not a directory", root_.string()));
  encoding_.invalid_raw = {32001};
  encoding_.width_px = options_.camera.width_px;
  encoding_.height_px = options_.camera.height_px;
  std::vector<fs::path> files;
  if (options_.split == "train") {
    if (!options_.subset.empty() && options_.subset != "original" && options_.subset != "rotated")
      throw core::Error(fmt::format("ICVL train subset '{}' is unknown (known: original, rotated)", options_.subset));
    files.push_back(root_ / "Training" / "labels.txt");
    image_root_ = root_ / "Training" / "Depth";
  } else if (options_.split == "test") {
    if (!options_.subset.empty() && options_.subset != "test_seq_1" && options_.subset != "test_seq_2")
      throw core::Error(fmt::format("ICVL test subset '{}' is unknown (known: test_seq_1, test_seq_2)", options_.subset));
    for (const char* seq : {"test_seq_1", "test_seq_2"})
      if (options_.subset.empty() || options_.subset == seq)
        files.push_back(first_existing({root_ / "Testing" / fmt::format("{}.txt", seq), root_ / fmt::format("{}.txt", seq)}));
    image_root_ = root_ / "Testing" / "Depth";
  } else {
    throw core::Error(fmt::format("ICVL split '{}' is unknown (known: train, test)", options_.split));
  }
  for (const fs::path& file : files) {
    IcvlLabelFile parsed = read_icvl_labels(file, options_.skip_malformed_lines);
    if (!parsed.skipped_lines.empty())
      notes_.push_back(fmt::format("{}: left out {} malformed label lines (first: line {})", file.string(),
                                   parsed.skipped_lines.size(), parsed.skipped_lines.front()));
    for (IcvlLabel& l : parsed.labels) {
      if (options_.split == "train" && !options_.subset.empty() &&
          icvl_is_rotated_copy(l.image_path) != (options_.subset == "rotated"))
        continue;
      labels_.push_back(std::move(l));
    }
  }
  if (!options_.labels_only && !labels_.empty() && !fs::is_regular_file(image_path(0)))
    throw core::Error(fmt::format("{}: depth image of the first label ({}) is missing (use labels-only to read labels alone)",
                            image_path(0).string(), labels_.front().image_path));
}

const JointLayout& IcvlDataset::layout() const { return benchmark_joints("icvl").layout; }

Frame IcvlDataset::load(std::size_t index) const {
  if (index >= labels_.size()) throw core::Error(fmt::format("ICVL frame {} out of range ({} frames)", index, labels_.size()));
  const IcvlLabel& l = labels_[index];
  Frame f;
  const std::string stem = l.image_path.substr(0, l.image_path.rfind('.'));
  f.id = stem;
  f.sequence = l.image_path.substr(0, l.image_path.find('/'));
  f.camera = options_.camera;
  f.layout = &layout();
  f.joints = joints_from_uvd(l.uvd, f.camera);
  if (!options_.labels_only) f.depth = read_depth_png(image_path(index), encoding_);
  return f;
}

}  // namespace hf::datasets
