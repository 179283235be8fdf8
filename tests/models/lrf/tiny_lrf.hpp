#pragma once
// Hand-made Latent Regression Forests whose every prediction is known: a 3-joint latent tree
// (centroid → {joint 0, latent → {joint 1, joint 2}}), stages whose division offsets are chosen
// constants, and a flat depth frame whose centroid ρ0 is known.
#include "datasets/frame.hpp"
#include "models/lrf/lrf_forest.hpp"

namespace hf::lrf::testing {

// The LTM: vertex 0 the centroid, children joint 0 and a latent vertex, whose children are joints 1, 2.
latent_tree::LatentTreeModel three_joint_ltm();
// A forest of `trees` trees over three_joint_ltm(), every stage a single division node (no split)
// holding `root_offsets` (the root stage) or `latent_offsets` (the latent vertex's stage), plus
// `tree_shift_mm` × t added to every offset of tree t.
LrfForest constant_lrf(int trees, const std::array<float, 6>& root_offsets, const std::array<float, 6>& latent_offsets,
                       float tree_shift_mm = 0);
// A forest over the ICVL joints (16) and a random LTM of them, every stage one division node holding
// offsets (t + 1, …, t + 6) mm scaled by the stage's index + 1: a model file that round-trips.
LrfForest constant_icvl_lrf(int trees);
// A frame of the ICVL camera whose valid pixels are a flat square at depth_mm (centroid on the axis).
datasets::Frame flat_frame(double depth_mm);

}  // namespace hf::lrf::testing
