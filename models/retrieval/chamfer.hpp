#pragma once
// Chamfer distance between two edge images (thesis §4.2, re-ranking the kd-tree's neighbours):
//   d_cham(A, B) = ½ ( 1/|A| Σ_{a∈A} min_{b∈B} ‖a − b‖ + 1/|B| Σ_{b∈B} min_{a∈A} ‖a − b‖ )   (px)
// The inner minima are read from the exact Euclidean distance transform of the other image, so one
// transform of the query serves every candidate. The transform is Felzenszwalb & Huttenlocher's
// separable one (Theory of Computing 8, 2012, §2–3): per column the 1-D distance to the nearest edge
// pixel by two sweeps, then per row the lower envelope of the parabolas (x − x')² + g(x')²,
//   D(x, y) = min_x' ((x − x')² + g(x', y)²),   DT = √D,
// in integers (D ≤ 2·63², exact), O(64²) for a 64 × 64 image with no allocation: about an order of
// magnitude faster than OpenCV's DIST_MASK_PRECISE on these small images (`hf-predict
// bench-retrieval`), and the same values (both exact; tested). An image without edge pixels is
// kNoEdgeDistancePx from any other.
#include "models/retrieval/tiny_image.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace hf::retrieval {

using DistanceImage = std::array<float, kTinyPixels>;  // px to the nearest edge pixel

inline constexpr float kNoEdgeDistancePx = 64.0f * 1.41421356f;

// The exact Euclidean distance of every pixel to the nearest edge pixel; all kNoEdgeDistancePx
// when `edges` has none.
DistanceImage distance_transform(const EdgeImage& edges);

// The same transform by OpenCV (cv::distanceTransform, DIST_L2, DIST_MASK_PRECISE): the reference
// the tests and the bench compare distance_transform with.
DistanceImage distance_transform_opencv(const EdgeImage& edges);

// Mean over the edge pixels of `from` of `to_distance` (the directed half of the chamfer distance).
float directed_chamfer(const EdgeImage& from, const DistanceImage& to_distance);

// The symmetric chamfer distance above.
float chamfer_distance(const EdgeImage& a, const DistanceImage& a_distance, const EdgeImage& b, const DistanceImage& b_distance);

// The same sums over a list of edge pixels (row-major indices) instead of a scan of all 4,096.
std::vector<std::uint16_t> edge_pixels(const EdgeImage& edges);
float directed_chamfer(std::span<const std::uint16_t> from, const DistanceImage& to_distance);

// The chamfer distance of the query (its edge pixels and transform) to a candidate given only as an
// edge image, without the candidate's full transform (what the refinement's samples need, each seen
// once per query): the candidate → query half reads the query's transform at the candidate's edge
// pixels; the query → candidate half takes, per query edge pixel (x, y), the first pass of the
// transform above (g, the candidate's vertical distances) and min_x' ((x − x')² + g(x', y)²) searched
// outwards from x' = x, stopping once (x − x')² reaches the best found: exact, the same value as
// chamfer_distance with the candidate's transform, and a few columns per pixel instead of 4,096.
float chamfer_to_candidate(std::span<const std::uint16_t> query_pixels, const DistanceImage& query_distance, const EdgeImage& candidate);

}  // namespace hf::retrieval
