#pragma once
// Chamfer distance between two edge images (thesis §4.2, re-ranking the kd-tree's neighbours):
//   d_cham(A, B) = ½ ( 1/|A| Σ_{a∈A} min_{b∈B} ‖a − b‖ + 1/|B| Σ_{b∈B} min_{a∈A} ‖a − b‖ )   (px)
// The inner minima are read from the exact Euclidean distance transform of the other image
// (OpenCV's cv::distanceTransform, DIST_L2 with DIST_MASK_PRECISE), so one transform of the query
// serves every candidate. An image without edge pixels is kNoEdgeDistancePx from any other.
#include "models/retrieval/tiny_image.hpp"

#include <array>

namespace hf::retrieval {

using DistanceImage = std::array<float, kTinyPixels>;  // px to the nearest edge pixel

inline constexpr float kNoEdgeDistancePx = 64.0f * 1.41421356f;

// The exact Euclidean distance of every pixel to the nearest edge pixel; all kNoEdgeDistancePx
// when `edges` has none.
DistanceImage distance_transform(const EdgeImage& edges);

// Mean over the edge pixels of `from` of `to_distance` (the directed half of the chamfer distance).
float directed_chamfer(const EdgeImage& from, const DistanceImage& to_distance);

// The symmetric chamfer distance above.
float chamfer_distance(const EdgeImage& a, const DistanceImage& a_distance, const EdgeImage& b, const DistanceImage& b_distance);

}  // namespace hf::retrieval
