#pragma once
// Sixteen pixels of one image walking one tree in lockstep (AVX-512, checked at run time): each
// step gathers the sixteen lanes' node records, evaluates their depth-difference tests with two
// crop gathers and moves every lane to its child; a lane that reaches a leaf reports it and takes
// the next pixel, so the lanes stay busy however uneven the leaf depths. The node tables are
// structure of arrays, one entry per split node, so that one gather reads one field of sixteen
// nodes. The tests are depth_difference_at_scale_mm's arithmetic lane by lane (no FMA contraction:
// the file is compiled with -ffp-contract=off), so the leaves are those of the scalar walk.
#include "models/forest/probe_image.hpp"
#include "models/forest/tree_table.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hf::forest {

struct LockstepTreeTable {
  NodeRef root = leaf_ref(0);
  std::vector<float> u_dx_px_m, u_dy_px_m, v_dx_px_m, v_dy_px_m, threshold_mm;
  std::vector<NodeRef> child;  // [2 n] left (response < threshold), [2 n + 1] right

  std::size_t memory_bytes() const { return (threshold_mm.size() * 5 + child.size()) * 4; }
};

// Whether this CPU runs the lockstep walk (AVX-512F).
bool lockstep_walk_available();

// leaf[i] = the leaf reference (< 0) that pixel (x_px[i], y_px[i]) of `image` reaches, for
// `count` foreground pixels. Requires lockstep_walk_available().
void lockstep_walk(const LockstepTreeTable& tree, const ProbeImage& image, const std::uint16_t* x_px,
                   const std::uint16_t* y_px, std::size_t count, NodeRef* leaf);

}  // namespace hf::forest
