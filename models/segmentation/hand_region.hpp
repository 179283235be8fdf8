#pragma once
// Which pixels of a depth frame are the hand (with its wrist and some forearm, which the pixel
// forest labels as its own class), for every predictor. Four strategies:
//   all-valid          every valid pixel: synthetic packs render nothing but hand and forearm;
//   joint-radius       valid pixels within radius_mm of the annotated joints' centre: the standard
//                      ground-truth crop of the benchmarks. It reads the ground truth, so it is for
//                      evaluating a classifier apart from segmentation, never a result on its own;
//   nearest-component  the connected surface nearest the camera (third-person and desk views, the
//                      guided-optimisation paper's I' = {x | I(x) < min I + θ_h}, §4, made robust):
//                      grown from the nearest valid pixel through 4-neighbours whose depths differ by
//                      less than depth_step_mm, no deeper than the seed plus depth_extent_mm (θ_h),
//                      and within radius_mm of the seed; a component under min_component_px (flying
//                      pixels, specks) is passed over for the next nearest seed;
//   bottom-edge        egocentric frames (CVAR, AR glasses): of the components that touch the
//                      bottom rows, the nearest by mean depth, cut at radius_mm from its far end
//                      (the pixel geodesically farthest from the bottom edge: the fingertips).
// No strategy but joint-radius reads anything but the depth image and the camera.
#include "datasets/frame.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hf::segmentation {

enum class HandRegionStrategy { kAllValid, kJointRadius, kNearestComponent, kBottomEdge };

// "all-valid", "joint-radius", "nearest-component", "bottom-edge"; throws hf::core::Error naming
// the known ones for anything else.
HandRegionStrategy hand_region_strategy(const std::string& name);
std::string to_string(HandRegionStrategy s);
std::vector<std::string> hand_region_strategy_names();

struct HandRegionSettings {
  HandRegionStrategy strategy = HandRegionStrategy::kAllValid;
  double radius_mm = 200;        // joint-radius: around the joints' centre; components: around seed / far end
  double depth_step_mm = 15;     // neighbours join when their depths differ by less
  double depth_extent_mm = 300;  // θ_h: nearest-component keeps nothing deeper than seed + this
  int min_component_px = 60;     // smaller components are not hands
  int bottom_rows = 4;           // bottom-edge: rows whose pixels seed the components

  // Throws hf::core::Error naming `who` and the setting for a value out of range.
  void check(const std::string& who) const;
};

// Row-major mask (1 = hand) of `frame`'s depth image; all zeros when no region qualifies.
std::vector<std::uint8_t> hand_region(const datasets::Frame& frame, const HandRegionSettings& s);

// A mask against reference hand pixels (e.g. the relabelled parts): how much of the hand it keeps
// and how much of what it keeps is hand.
struct RegionScore {
  std::uint64_t kept = 0, hand = 0, kept_hand = 0;
  double recall() const { return hand ? static_cast<double>(kept_hand) / static_cast<double>(hand) : 0.0; }
  double precision() const { return kept ? static_cast<double>(kept_hand) / static_cast<double>(kept) : 0.0; }
  void merge(const RegionScore& o) { kept += o.kept, hand += o.hand, kept_hand += o.kept_hand; }
};
RegionScore score_region(const std::vector<std::uint8_t>& mask, const std::vector<std::uint8_t>& hand_mask);

}  // namespace hf::segmentation
