#pragma once
// What HSO's energies and forests read of one depth frame, prepared once per frame: the hand's
// pixels (the model's segmentation, from the depth alone), its centroid p_1 = CoM(Z), the probe image
// of Eq. 5, the hand's depth (valid only on the silhouette) and the silhouette's distance transform
// (OpenCV's exact Euclidean one, in pixels: 0 on the silhouette, the distance to its nearest pixel
// elsewhere) that the silver energy's Eq. 3 reads.
#include "datasets/frame.hpp"
#include "models/forest/hand_parts/probe_image.hpp"
#include "models/pose_regression/hand_centroid.hpp"

#include <cstdint>
#include <vector>

namespace hf::hso {

struct HsoModel;

struct ObservedFrame {
  datasets::Camera camera;
  int width_px = 0, height_px = 0;
  std::vector<std::uint8_t> silhouette;     // row-major, 1 on the hand
  std::vector<float> hand_depth_mm;         // row-major, the depth on the silhouette, 0 elsewhere
  std::vector<float> distance_px;           // row-major distance transform of the silhouette
  int box_u0 = 0, box_v0 = 0, box_u1 = 0, box_v1 = 0;  // the silhouette's bounding box, half-open
  pose_regression::HandCentroid centroid;
  forest::ProbeImage probes;
  forest::ProbeRatios ratios;

  bool on_image(int u, int v) const { return u >= 0 && v >= 0 && u < width_px && v < height_px; }
  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * width_px + u; }
};

// The frame with `silhouette` (row-major, the depth's size) as the hand's pixels.
ObservedFrame observe_frame(const datasets::Frame& frame, std::vector<std::uint8_t> silhouette, std::uint16_t background_depth_mm,
                            forest::ProbeRatios ratios);
// The frame segmented with `model`'s segmentation and probe ratios.
ObservedFrame observe_frame(const HsoModel& model, const datasets::Frame& frame);

}  // namespace hf::hso
