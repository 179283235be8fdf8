#pragma once
// A configurable image-sequence loader: depth PNGs found by a file pattern, an optional per-pixel
// colour-coded part-label PNG beside each, and an optional joint file. It serves MSHD (Sharp et al.,
// CHI 2015), whose synthetic set's layout is unverified (no loader or sample of it is public), and
// any other data kept as numbered images.
//
// Patterns are paths relative to the root with two placeholders: {seq} (a sequence name; sequences
// are discovered from the first path component holding it, unless listed) and {index} (the frame
// number's digits, file name only). Frames of a sequence are ordered by the numeric value of {index}.
// The joint file (pattern with {seq} allowed) holds one line per frame in that order: an optional
// leading name token, then J x (x, y, z) mm, or J x (u px, v px, d mm) when `joints_uvd`.
//
// MSHD preset (unverified, from the papers and the real "FingerPaint" sequences of the same
// download): depth "{seq}_depth/{seq}_depth_{index}.png" in 0.1 mm units with 0 = no reading, labels
// "{seq}_labels/{seq}_labels_{index}.png" where pure white and pure black are not hand, Kinect v2
// depth intrinsics, 21 joints in the canonical order (joint set "mshd"), no joint file.
#include "datasets/camera.hpp"
#include "datasets/depth_png.hpp"
#include "datasets/frame.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hf::datasets {

struct LabelColour {
  std::uint8_t r = 0, g = 0, b = 0;
  std::uint8_t part = 0;  // datasets/hand_parts.hpp id
};

struct ImageSequenceOptions {
  std::string name = "mshd";
  std::vector<std::string> sequences;  // empty: discovered from the depth pattern
  std::string depth_pattern = "{seq}_depth/{seq}_depth_{index}.png";
  std::string labels_pattern = "{seq}_labels/{seq}_labels_{index}.png";  // empty: no part labels
  bool labels_required = false;  // a missing label image is an error rather than a frame without parts
  double depth_scale_mm = 0.1;
  std::vector<std::uint16_t> invalid_raw = {0};
  double max_valid_mm = 1e9;
  Camera camera = kinect2_camera();
  std::string joints_file;  // empty: frames carry no joints (all invalid)
  std::string joint_layout = "mshd";
  bool joints_uvd = false;
  std::vector<LabelColour> label_colours = {{255, 255, 255, 17}, {0, 0, 0, 17}};  // 17 = background
  std::uint8_t unmapped_colour_part = 255;  // hand pixel of an unlisted colour: unlabelled
};

ImageSequenceOptions mshd_preset();

class ImageSequenceDataset : public FrameSource {
 public:
  ImageSequenceDataset(const std::filesystem::path& root, ImageSequenceOptions options);

  std::size_t size() const override { return frames_.size(); }
  Frame load(std::size_t index) const override;
  const JointLayout& layout() const override;
  Camera camera() const override { return options_.camera; }
  std::string name() const override { return options_.name; }

  const std::vector<std::string>& sequences() const { return sequences_; }
  std::filesystem::path depth_path(std::size_t index) const { return frames_.at(index).depth; }

 private:
  struct Entry {
    std::size_t sequence = 0;
    std::string index_text;
    std::filesystem::path depth, labels;
    std::vector<double> joint_values;
  };
  std::filesystem::path root_;
  ImageSequenceOptions options_;
  DepthEncoding encoding_;
  std::vector<std::string> sequences_;
  std::vector<Entry> frames_;
};

}  // namespace hf::datasets
