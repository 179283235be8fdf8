#pragma once
// ICVL on its own layout, unchanged:
//   <root>/Training/labels.txt, <root>/Training/Depth/<folder>/image_NNNN.png
//   <root>/Testing/test_seq_{1,2}.txt, <root>/Testing/Depth/test_seq_{1,2}/image_NNNN.png
// (the test label files are also found directly in <root>, as in a labels-only mirror).
// Depth: 16-bit PNG, 320x240, mm; 32001 and 0 are no reading. Joints: 16, lifted from uvd with the
// camera of all published ICVL errors (fx 240.99, fy 240.96, cx 160, cy 120; 241.42 is the other
// convention in circulation, selectable through `camera`).
#include "datasets/camera.hpp"
#include "datasets/depth_png.hpp"
#include "datasets/frame.hpp"
#include "datasets/icvl_labels.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hf::datasets {

struct IcvlOptions {
  std::string split = "test";  // "train" or "test"
  // train: "" (all), "original" or "rotated" (the in-plane-rotated copies); test: "", "test_seq_1", "test_seq_2"
  std::string subset;
  bool labels_only = false;           // do not require the depth images (frames come without depth)
  bool skip_malformed_lines = false;  // leave out label lines with the wrong number of values (reported)
  Camera camera = icvl_camera();
};

class IcvlDataset : public FrameSource {
 public:
  IcvlDataset(const std::filesystem::path& root, IcvlOptions options);

  std::size_t size() const override { return labels_.size(); }
  Frame load(std::size_t index) const override;
  const JointLayout& layout() const override;
  Camera camera() const override { return options_.camera; }
  std::string name() const override { return "icvl-" + options_.split; }

  const IcvlLabel& label(std::size_t index) const { return labels_.at(index); }
  bool is_rotated_copy(std::size_t index) const { return icvl_is_rotated_copy(labels_.at(index).image_path); }
  const std::vector<std::string>& notes() const { return notes_; }
  std::filesystem::path image_path(std::size_t index) const { return image_root_ / labels_.at(index).image_path; }

 private:
  std::filesystem::path root_, image_root_;
  IcvlOptions options_;
  DepthEncoding encoding_;
  std::vector<IcvlLabel> labels_;
  std::vector<std::string> notes_;
};

}  // namespace hf::datasets
