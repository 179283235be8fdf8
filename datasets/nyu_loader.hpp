#pragma once
// NYU (Tompson et al., TOG 2014) on its own layout: <root>/{train,test}/joint_data.mat and per frame
// depth_K_NNNNNNN.png (K = kinect 1..3, NNNNNNN from 0000001). Depth: 8-bit RGB PNG with
// depth_mm = (G << 8) | B; 2001 (and 0) is background. Joints: 36 in xyz mm, y-up as NYU's
// camera says, from joint_xyz (or from joint_uvd lifted through the camera; the two are
// cross-checked when the dataset is opened), or the 14-joint evaluation subset (joint set "nyu14").
// Named subsets of the test split: the two subjects, frames 1-2440 ("subject1") and 2441-8252
// ("subject2"). The 0- or 1-based pixel origin of joint_uvd is unverified (at most one pixel).
#include "datasets/camera.hpp"
#include "datasets/depth_png.hpp"
#include "datasets/frame.hpp"
#include "datasets/nyu_labels.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace hf::datasets {

struct NyuOptions {
  std::string split = "test";     // "train" or "test"
  int kinect = 1;                 // 1 frontal (the benchmark's), 2 and 3 the side views
  std::string subset;             // test: "", "subject1", "subject2"
  std::string joint_set = "nyu";  // "nyu" (36) or "nyu14" (evaluation subset)
  std::string joint_source = "xyz";  // "xyz" (joint_xyz) or "uvd" (joint_uvd through the camera)
  double max_label_disagreement_mm = 5.0;  // joint_xyz vs lifted joint_uvd, beyond which opening fails
  bool labels_only = false;
  Camera camera = nyu_camera();
};

class NyuDataset : public FrameSource {
 public:
  NyuDataset(const std::filesystem::path& root, NyuOptions options);

  std::size_t size() const override { return count_; }
  Frame load(std::size_t index) const override;
  const JointLayout& layout() const override;
  Camera camera() const override { return options_.camera; }
  std::string name() const override { return "nyu-" + options_.split; }

  const NyuLabels& labels() const { return *labels_; }
  // Frame number within the split's files (1-based, as in depth_1_0000001.png) of dataset index i.
  std::size_t file_number(std::size_t index) const { return first_ + index + 1; }
  std::filesystem::path image_path(std::size_t index) const;
  double label_disagreement_mm() const { return disagreement_mm_; }

 private:
  std::filesystem::path dir_;
  NyuOptions options_;
  DepthEncoding encoding_;
  std::shared_ptr<const NyuLabels> labels_;
  std::size_t first_ = 0, count_ = 0;
  double disagreement_mm_ = 0;
};

}  // namespace hf::datasets
