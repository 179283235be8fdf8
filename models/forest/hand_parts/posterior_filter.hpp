#pragma once
// A depth-gated box filter of the per-pixel class posteriors, applied between Eq. (4) (the tree
// average) and Eq. (5) (the argmax). A pixel's label is then decided by the posteriors of the
// hand pixels around it that lie on the same surface: within `radius_mm` of it across the image
// (the window shrinks with depth like the features' offsets, r_px = radius_mm * f_px / I(x)) and
// within `depth_gate_mm` of its depth, so a finger in front of the palm does not vote for the palm
// behind it. Many of the forest's per-pixel errors are scattered pixels and ragged part boundaries,
// which neighbours on the same surface outvote (measured in train/docs/accuracy.md, section 5).
//
// Separable, as the cross-bilateral filters of Paris & Durand: a pass along the rows, then one
// along the columns of the row-filtered posteriors, each averaging the classified pixels of the
// window whose depth is within the gate of the centre pixel's (box weights). Cost 2 (2 r + 1)
// class-count multiply-adds per pixel. Pixels that were not classified (off the hand, or left out
// of a subset) neither vote nor change.
#include <cstdint>
#include <span>
#include <vector>

namespace hf::forest {

struct PosteriorFilter {
  double radius_mm = 0.0;       // 0: off (the posterior of Eq. 4 is used as it is)
  double depth_gate_mm = 15.0;  // neighbours further from the centre pixel's depth do not vote

  bool enabled() const { return radius_mm > 0.0; }
};

// Filters `posterior` ([pixel.size()][class_count], row i belongs to image pixel pixel[i] =
// y * width_px + x, ascending) in place; depth_mm[p] is the depth of image pixel p, focal_px the
// camera's focal length. Each filtered row still sums to 1 when the input rows did.
void filter_posteriors(const PosteriorFilter& filter, std::span<const float> depth_mm, int width_px, int height_px,
                       double focal_px, std::span<const std::uint32_t> pixel, int class_count,
                       std::vector<float>& posterior);

}  // namespace hf::forest
