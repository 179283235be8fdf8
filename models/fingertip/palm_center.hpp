#pragma once
// Stage 3a: the palm centre is the centre of the largest circle inscribed in the blob, found as the
// maximum of the distance transform. The pixel radius is scaled by depth / fx before taking the
// maximum, so that the forearm, nearer the camera and so wider in pixels, does not win over the
// palm (a metric inscribed circle; the paper states the pixel version).
#include "models/fingertip/hand_blobs.hpp"

#include <Eigen/Core>

namespace hf::fingertip {

struct PalmCircle {
  cv::Point center_px;
  Eigen::Vector3f center_mm = Eigen::Vector3f::Zero();
  double radius_mm = 0;
  double radius_px = 0;
};

PalmCircle find_palm_center(const HandBlob& blob, const PixelCloud& cloud, const datasets::Camera& camera);

}  // namespace hf::fingertip
