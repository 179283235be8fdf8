#pragma once
// Sixteen pixels of one image walking one tree in lockstep (AVX-512, checked at run time): each
// step gathers the sixteen lanes' node records, evaluates their depth-difference tests with two
// crop gathers and moves every lane to its child; a lane that reaches a leaf reports it and takes
// the next pixel, so the lanes stay busy however uneven the leaf depths. The walk reads the
// forest's own tree table (tree_table.hpp), no copy of it: a split node is one 28-byte record
// (four offsets, threshold, two children), so one gather with the index record * 7 + field reads
// one field of sixteen records, which sit in the cache lines the next gathers of the step read
// too. The tests are depth_difference_at_scale_mm's arithmetic lane by lane (no FMA contraction:
// the file is compiled with -ffp-contract=off), so the leaves are those of the scalar walk.
#include "models/forest/engine/tree_table.hpp"
#include "models/forest/hand_parts/depth_difference_feature.hpp"
#include "models/forest/hand_parts/probe_image.hpp"

#include <cstddef>
#include <cstdint>

namespace hf::forest {

// Whether this CPU runs the lockstep walk (AVX-512F).
bool lockstep_walk_available();
// Whether the walk can index this tree: gather indices are 32-bit, record * 7 + 6 must fit.
bool lockstep_walk_fits(const TreeTable<DepthDifferenceFeature>& tree);

// leaf[i] = the leaf reference (< 0) that pixel (x_px[i], y_px[i]) of `image` reaches, for
// `count` foreground pixels. Requires lockstep_walk_available() and lockstep_walk_fits(tree).
void lockstep_walk(const TreeTable<DepthDifferenceFeature>& tree, const ProbeImage& image, const std::uint16_t* x_px,
                   const std::uint16_t* y_px, std::size_t count, NodeRef* leaf);

}  // namespace hf::forest
