#pragma once
// The normalised query of the hierarchical search (thesis §4.1, on depth): the segmented hand cropped
// around its centroid ρ0, scaled by its depth to a fixed metric box of box_mm × box_mm, resampled to a
// 64 × 64 tiny depth image, plus its edge image.
//
// Tiny pixel (i, j) samples the frame's pixel nearest to
//   u = u0 + (i + 1/2 − 32) · box_mm · fx / (64 · z0),   v = v0 + (j + 1/2 − 32) · box_mm · fy / (64 · z0),
// where (u0, v0) is ρ0's projection and z0 its depth: a hand of the same size covers the same tiny pixels
// at any distance and under any camera (the normalisation rescales by the frame's own intrinsics).
// A hand pixel's value is its depth relative to z0 over ±box_mm/2, quantised to 0..254 (0 nearest);
// a pixel off the hand is 255 (as far as the box reaches). The edge image marks hand pixels with a
// 4-neighbour off the hand (the silhouette, the thesis's only cue) or across a depth step of more than
// edge_step_mm (depth adds the inner contours colour silhouettes cannot see).
#include "datasets/frame.hpp"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace hf::retrieval {

inline constexpr int kTinySide = 64;
inline constexpr int kTinyPixels = kTinySide * kTinySide;
inline constexpr std::uint8_t kTinyBackground = 255;

using TinyImage = std::array<std::uint8_t, kTinyPixels>;  // row-major, values as above
using EdgeImage = std::array<std::uint8_t, kTinyPixels>;  // 1 = edge pixel

struct TinyImageSettings {
  double box_mm = 240;        // side of the metric box around ρ0
  double edge_step_mm = 20;   // a depth step larger than this between 4-neighbours is an edge
  int min_hand_px = 30;       // fewer segmented valid pixels: no hand in the frame
};

struct NormalisedQuery {
  Eigen::Vector3d centre_mm{0, 0, 0};  // ρ0, the mean of the segmented pixels' 3-D points
  TinyImage tiny{};
  EdgeImage edges{};
};

// The normalised hand of `frame` over the pixels where `mask` (row-major, the depth's size) is
// non-zero; nullopt when fewer than settings.min_hand_px valid pixels are segmented.
std::optional<NormalisedQuery> normalise_hand(const datasets::Frame& frame, std::span<const std::uint8_t> mask,
                                              const TinyImageSettings& settings);

// The edge image of a tiny image (the rule above; the step in quantisation levels of `box_mm`).
EdgeImage tiny_edges(const TinyImage& tiny, const TinyImageSettings& settings);

// 64 × 64 bits, 8 to a byte (pixel k in byte k / 8, bit k % 8): how the database stores edge images.
inline constexpr int kPackedEdgeBytes = kTinyPixels / 8;
void pack_edges(const EdgeImage& edges, std::uint8_t* out);
EdgeImage unpack_edges(const std::uint8_t* packed);

}  // namespace hf::retrieval
