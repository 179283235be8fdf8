#pragma once
// Occlusion-aware labelling of a measured depth frame with a posed hand model (the guided-optimisation
// paper, section 7): every valid pixel is back-projected, a ray is cast from the camera through the
// measured point and beyond, and the pixel takes the part of the first hit. Because the first hit is
// the visible surface, a finger in front of another labels the pixels it covers, whatever bone is
// nearest in 3D.
//
// Outcomes per valid pixel:
//   agree           - the ray hits the model within agreement_tolerance_mm of the measured depth:
//                     the hit's part;
//   measured_behind - the hit lies more than the tolerance in front of the measurement (the model
//                     covers a pixel where the sensor sees farther): unlabelled, reported;
//   measured_front  - the hit lies more than the tolerance behind the measurement (something, or the
//                     real hand, is in front of the model): unlabelled, reported;
//   missed_hand     - no hit, but the measured point lies within hand_region_mm of the skeleton:
//                     unlabelled (a hand pixel the model does not cover; left out of training);
//   background      - no hit and far from the skeleton.
// Invalid pixels are background.
#include "datasets/camera.hpp"
#include "datasets/depth_image.hpp"
#include "datasets/frame.hpp"
#include "labeling/hand_renderer.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::labeling {

struct PartLabelSettings {
  double agreement_tolerance_mm = 20.0;
  double hand_region_mm = 30.0;
  PacketWidth packet_width = PacketWidth::k16;
  nlohmann::json to_json() const;
};

enum class PixelOutcome : std::uint8_t { kInvalid, kBackground, kAgree, kMeasuredBehind, kMeasuredFront, kMissedHand };

struct LabelStats {
  std::size_t valid = 0, background = 0, agree = 0, measured_behind = 0, measured_front = 0, missed_hand = 0;
  std::size_t hand_pixels() const { return agree + measured_behind + measured_front + missed_hand; }
  std::size_t unlabelled() const { return measured_behind + measured_front + missed_hand; }
  double unlabelled_fraction() const { return hand_pixels() ? double(unlabelled()) / hand_pixels() : 0.0; }
  double disagreement_fraction() const {
    return hand_pixels() ? double(measured_behind + measured_front) / hand_pixels() : 0.0;
  }
  LabelStats& operator+=(const LabelStats& o);
};

struct LabelResult {
  datasets::PartLabelImage parts;
  std::vector<PixelOutcome> outcome;  // per pixel
  LabelStats stats;
  std::size_t rays_cast = 0;
};

// `renderer` must already hold the fitted pose. The camera must match the depth image's size.
LabelResult label_by_ray_casting(const HandRenderer& renderer, const datasets::DepthImage& depth, const datasets::Camera& camera,
                                 const PartLabelSettings& settings = {});

}  // namespace hf::labeling
