#pragma once
// Which pixels of a frame belong to the hand for the per-pixel classifier. The RDF papers assume a
// segmented hand (Keskin et al. 2012, Sec. 3); synthetic packs render only hand and forearm, so
// every valid pixel qualifies, while real frames carry body and clutter: there the hand is the
// valid pixels within `radius_mm` of the centre of the annotated joints (the standard
// ground-truth-centred crop of the benchmarks).
#include "datasets/frame.hpp"

#include <cstdint>
#include <vector>

namespace hf::forest {

struct HandSegmentation {
  double radius_mm = 0;  // 0: every valid pixel is hand
};

// Row-major mask (1 = hand) of `frame`'s depth image. With radius_mm > 0 and no valid joint, the
// mask is empty of hand pixels.
std::vector<std::uint8_t> segment_hand(const datasets::Frame& frame, const HandSegmentation& s);

}  // namespace hf::forest
