#pragma once
// A small dataset pack of toy "hands" that the forest tests write themselves: per frame three
// rectangles at three depths carrying three part labels (palm 0 at ~420 mm, index_1 4 at ~650 mm,
// forearm 16 at ~900 mm), 20-40 px wide, placed at random. Depth-difference tests that probe inside
// the own rectangle against the background tell them apart, except where no random offset fits
// inside a small rectangle, so a good forest labels nearly all of them right.
#include "models/forest/hand_parts/rdf_settings.hpp"

#include <cstdint>
#include <filesystem>

namespace hf::forest::testing {

// The forest settings the toy packs are learnt with: 2 trees of depth 12, short offsets.
inline RdfSettings toy_rdf_settings() {
  RdfSettings s;
  s.trees = 2;
  s.max_depth = 12;
  s.candidate_features = 100;
  s.pixels_per_image = 300;
  s.offset_radius_px_m = 8;
  s.seed = 5;
  return s;
}

inline constexpr std::uint8_t kToyLabels[3] = {0, 4, 16};

void write_toy_hand_pack(const std::filesystem::path& path, int frames, std::uint64_t seed);

}  // namespace hf::forest::testing
