#pragma once
// The depth image a depth-difference feature probes: whole-millimetre depths of a segmented hand,
// cropped to the bounding box of its pixels. Every probe outside the crop, on an invalid pixel or
// on a pixel outside the segmentation reads `background_depth_mm` — the "large positive constant"
// of Shotton et al. (CVPR 2011, Sec. 2.2) — so the crop loses nothing. The image carries the
// probe ratios of its frame's camera against the forest's training camera (probe_ratios.hpp), which
// every walk and the trainer multiply into the offset scale of each pixel.
#include "datasets/depth_image.hpp"
#include "models/forest/hand_parts/probe_ratios.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace hf::forest {

class ProbeImage {
 public:
  ProbeImage() = default;
  // Keeps the valid pixels of `depth` where `mask` (row-major, same size; empty = all) is non-zero.
  ProbeImage(const datasets::DepthImage& depth, std::span<const std::uint8_t> mask, std::uint16_t background_depth_mm,
             ProbeRatios ratios);

  std::uint16_t background_mm() const { return background_mm_; }
  ProbeRatios ratios() const { return ratios_; }
  // Depth at full-image pixel (x, y); background outside the crop.
  std::uint16_t at(int x, int y) const {
    const int cx = x - x0_, cy = y - y0_;
    if (static_cast<unsigned>(cx) >= static_cast<unsigned>(width_) || static_cast<unsigned>(cy) >= static_cast<unsigned>(height_))
      return background_mm_;
    return depth_mm_[static_cast<std::size_t>(cy) * width_ + cx];
  }
  bool foreground(int x, int y) const { return at(x, y) != background_mm_; }
  int crop_x0() const { return x0_; }
  int crop_y0() const { return y0_; }
  int crop_width() const { return width_; }
  int crop_height() const { return height_; }
  // The crop, row-major, crop_width() × crop_height() (null when nothing was kept).
  const std::uint16_t* crop_data() const { return depth_mm_.empty() ? nullptr : depth_mm_.data(); }
  std::size_t memory_bytes() const { return depth_mm_.size() * sizeof(std::uint16_t); }

 private:
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  std::uint16_t background_mm_ = 10000;
  ProbeRatios ratios_;
  std::vector<std::uint16_t> depth_mm_;
};

}  // namespace hf::forest
