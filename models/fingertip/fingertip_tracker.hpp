#pragma once
// Stage 6b: fingertips held at their last known position while occluded. Each track is continued
// by the nearest unclaimed detection within `gate_distance_mm`; a track without one is reported as
// held for up to `max_missed_frames` frames, then dropped.
#include "models/fingertip/fingertip_settings.hpp"
#include "models/fingertip/hand_model.hpp"

#include <optional>
#include <vector>

namespace hf::fingertip {

class FingertipTracker {
 public:
  explicit FingertipTracker(TrackerSettings settings) : settings_(settings) {}
  // Fills the free fingertip slots of `model` with held tracks; call once per frame, in order.
  void update(HandModel& model);
  void reset() {
    tracks_.clear();
    previous_palm_mm_.reset();
  }
  // The last frame's palm centre when it found a hand: the prior of the hand choice.
  const std::optional<Eigen::Vector3d>& previous_palm_mm() const { return previous_palm_mm_; }
  std::size_t track_count() const { return tracks_.size(); }

 private:
  struct Track {
    Keypoint last;
    int missed = 0;
  };
  TrackerSettings settings_;
  std::vector<Track> tracks_;
  std::optional<Eigen::Vector3d> previous_palm_mm_;
};

}  // namespace hf::fingertip
