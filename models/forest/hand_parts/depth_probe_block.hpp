#pragma once
// A block of training pixels laid out for evaluating one depth-difference feature on all of them
// in one loop: the trainer's inner loop (tree_trainer.hpp, BlockResponses) loads a block of a
// node's samples once and then evaluates every candidate feature on it. Structure of arrays, one
// entry per pixel: its image crop, its position in crop coordinates, the crop's size, the offset
// scale per axis (probe_scale: 1000 / I(x) times the image's probe ratios) and the depth I(x). With AVX-512 (checked at run time) sixteen pixels are
// probed at once with gathers; the result is the same bit for bit as the portable loop, which is
// depth_difference_at_scale_mm on the pixel's ProbeImage (a test compares them).
#include "models/forest/hand_parts/depth_difference_feature.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hf::forest {

struct DepthProbeBlock {
  std::vector<const std::uint16_t*> crop;  // ProbeImage::crop_data(); one readable element past the end
  std::vector<std::int32_t> cx, cy;        // pixel in crop coordinates
  std::vector<std::int32_t> width, height; // crop size
  std::vector<float> scale_x, scale_y;     // probe_scale(I(x), ratios), as depth_difference_mm computes it
  std::vector<float> depth_mm;             // I(x)
  std::uint16_t background_mm = 10000;

  std::size_t size() const { return depth_mm.size(); }
  void clear() { resize(0); }
  void resize(std::size_t n);
  // Entry i (< size()) becomes foreground pixel (x, y) of `image`.
  void set(std::size_t i, const ProbeImage& image, int x, int y);
  // The same with the pixel's depth I(x) = image.at(x, y) known (the trainer keeps it per sample:
  // reading it from the image is a cache miss per sample per level, a quarter of the training time
  // on 6,000 frames).
  void set(std::size_t i, const ProbeImage& image, int x, int y, std::uint16_t depth_mm);
  // Appends foreground pixel (x, y) of `image`.
  void push(const ProbeImage& image, int x, int y) {
    resize(size() + 1);
    set(size() - 1, image, x, y);
  }
  std::size_t memory_bytes() const;
};

// out[i] = F_{u,v} at pixel i of the block, in mm (AVX-512 when the CPU has it).
void depth_differences(const DepthDifferenceFeature& f, const DepthProbeBlock& block, float* out);
// The same, one pixel at a time on any CPU (the reference of the vector path).
void depth_differences_portable(const DepthDifferenceFeature& f, const DepthProbeBlock& block, float* out);

}  // namespace hf::forest
