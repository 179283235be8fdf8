#include "datasets/nyu_loader.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"

#include <fmt/format.h>

namespace hf::datasets {

namespace fs = std::filesystem;

NyuDataset::NyuDataset(const fs::path& root, NyuOptions options) : options_(std::move(options)) {
  if (options_.split != "train" && options_.split != "test")
    throw core::Error(fmt::format("NYU split '{}' is unknown (known: train, test)", options_.split));
  if (options_.kinect < 1 || options_.kinect > 3) throw core::Error(fmt::format("NYU kinect {} is not 1, 2 or 3", options_.kinect));
  if (options_.joint_set != "nyu" && options_.joint_set != "nyu14")
    throw core::Error(fmt::format("NYU joint set '{}' is unknown (known: nyu, nyu14)", options_.joint_set));
  if (options_.joint_source != "xyz" && options_.joint_source != "uvd")
    throw core::Error(fmt::format("NYU joint source '{}' is unknown (known: xyz, uvd)", options_.joint_source));
  // <root>/<split>/ as released, or <root> itself when it is the split folder.
  dir_ = root / options_.split;
  if (!fs::is_regular_file(dir_ / "joint_data.mat") && fs::is_regular_file(root / "joint_data.mat")) dir_ = root;
  labels_ = std::make_shared<const NyuLabels>(dir_ / "joint_data.mat");
  if (options_.kinect > labels_->kinect_count())
    throw core::Error(fmt::format("{}: variable 'joint_uvd' holds {} kinects, kinect {} was asked for",
                            labels_->path().string(), labels_->kinect_count(), options_.kinect));
  std::size_t worst = 0;
  disagreement_mm_ = labels_->max_uvd_xyz_disagreement_mm(options_.kinect, options_.camera, &worst);
  if (disagreement_mm_ > options_.max_label_disagreement_mm)
    throw core::Error(fmt::format("{}: 'joint_xyz' and 'joint_uvd' disagree by {:.2f} mm at frame {} (tolerance {} mm)",
                            labels_->path().string(), disagreement_mm_, worst + 1, options_.max_label_disagreement_mm));

  const std::size_t n = labels_->frame_count();
  first_ = 0;
  count_ = n;
  if (!options_.subset.empty()) {
    // The two test subjects, as usually cited: frames 1-2440 and 2441-8252.
    constexpr std::size_t kSubjectBoundary = 2440;
    if (options_.split != "test" || (options_.subset != "subject1" && options_.subset != "subject2"))
      throw core::Error(fmt::format("NYU subset '{}' is unknown for split '{}' (test has subject1, subject2)", options_.subset,
                              options_.split));
    if (n < kSubjectBoundary)
      throw core::Error(fmt::format("{}: {} test frames, fewer than the 2440 of subject 1", labels_->path().string(), n));
    if (options_.subset == "subject1") count_ = kSubjectBoundary;
    else {
      first_ = kSubjectBoundary;
      count_ = n - kSubjectBoundary;
    }
  }
  encoding_.packing = DepthPacking::kNyuRgb;
  encoding_.invalid_raw = {2001};
  encoding_.width_px = options_.camera.width_px;
  encoding_.height_px = options_.camera.height_px;
  if (!options_.labels_only && count_ > 0 && !fs::is_regular_file(image_path(0)))
    throw core::Error(fmt::format("{}: depth image of the first label is missing (use labels-only to read labels alone)",
                            image_path(0).string()));
}

const JointLayout& NyuDataset::layout() const { return benchmark_joints(options_.joint_set).layout; }

fs::path NyuDataset::image_path(std::size_t index) const {
  return dir_ / fmt::format("depth_{}_{:07d}.png", options_.kinect, file_number(index));
}

Frame NyuDataset::load(std::size_t index) const {
  if (index >= count_) throw core::Error(fmt::format("NYU frame {} out of range ({} frames)", index, count_));
  const std::size_t frame = first_ + index;
  Frame f;
  f.id = fmt::format("{}/{}_{:07d}", options_.split, options_.kinect, frame + 1);
  f.sequence = options_.split;
  f.camera = options_.camera;
  f.layout = &layout();
  JointPositions all(kNyuJointCount);
  for (int j = 0; j < kNyuJointCount; ++j) {
    const Eigen::Vector3d p = options_.joint_source == "xyz"
                                  ? labels_->xyz_mm(options_.kinect, frame, j)
                                  : options_.camera.uvd_to_xyz(labels_->uvd(options_.kinect, frame, j));
    if (p.z() > 0) all.set(j, p);
  }
  if (options_.joint_set == "nyu14") {
    const std::vector<int>& sel = nyu_evaluation_joints();
    f.joints = JointPositions(static_cast<int>(sel.size()));
    for (std::size_t i = 0; i < sel.size(); ++i) {
      f.joints.xyz_mm.col(static_cast<int>(i)) = all.xyz_mm.col(sel[i]);
      f.joints.valid[i] = all.valid[sel[i]];
    }
  } else {
    f.joints = std::move(all);
  }
  if (!options_.labels_only) f.depth = read_depth_png(image_path(index), encoding_);
  return f;
}

}  // namespace hf::datasets
