#pragma once
// Stage 2: hand blobs. Egocentric frames show the wrist entering from the bottom edge, so clusters
// are flood-filled (8-neighbours, depth continuity) from valid pixels near the bottom edge. The
// forearm is cut at `max_arm_length_mm` from the cluster's far end (the pixel geodesically farthest
// from the bottom), and a cluster is kept when its surface area lies within [min_area_m2,
// max_area_m2].
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/pixel_cloud.hpp"

#include <opencv2/core.hpp>
#include <vector>

namespace hf::fingertip {

struct HandBlob {
  cv::Mat mask;                   // CV_8U, image size, 255 inside
  cv::Mat base;                   // CV_8U, 255 where the blob is cut from the rest of the arm or meets the bottom edge
  std::vector<cv::Point> contour; // outer contour of the largest part, every pixel (CHAIN_APPROX_NONE)
  double area_m2 = 0;             // surface area of the kept pixels (each pixel d^2 / (fx fy))
  double cluster_area_m2 = 0;     // surface area of the whole bottom-seeded cluster before the cut
  int pixel_count = 0;
  cv::Point far_end_px;           // geodesically farthest pixel from the bottom seeds
  cv::Point2d arm_anchor_px;      // centroid of the base pixels: where the arm comes from
  bool arm_cut = false;
};

struct BlobSearchResult {
  std::vector<HandBlob> kept;      // area within the window
  std::vector<double> rejected_area_m2;  // clusters outside it (for the error analysis)
};

BlobSearchResult find_hand_blobs(const PixelCloud& cloud, const datasets::Camera& camera, const BlobSettings& settings);

}  // namespace hf::fingertip
