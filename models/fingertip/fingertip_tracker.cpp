#include "models/fingertip/fingertip_tracker.hpp"

#include <algorithm>
#include <limits>

namespace hf::fingertip {

void FingertipTracker::update(HandModel& model) {
  previous_palm_mm_.reset();
  if (model.found && model.palm_center.valid) previous_palm_mm_ = model.palm_center.xyz_mm;
  std::vector<int> detections;
  for (int i = 0; i < model.detected_fingertips; ++i) detections.push_back(i);
  std::vector<bool> claimed(HandModel::kFingertips, false);
  std::vector<Track> next;
  for (Track& t : tracks_) {
    int best = -1;
    double best_d = settings_.gate_distance_mm;
    for (int i : detections) {
      if (claimed[i]) continue;
      const double d = (model.fingertips[i].xyz_mm - t.last.xyz_mm).norm();
      if (d <= best_d) {
        best_d = d;
        best = i;
      }
    }
    if (best >= 0) {
      claimed[best] = true;
      next.push_back({model.fingertips[best], 0});
    } else if (t.missed + 1 <= settings_.max_missed_frames) {
      next.push_back({t.last, t.missed + 1});
    }
  }
  for (int i : detections)
    if (!claimed[i]) next.push_back({model.fingertips[i], 0});
  tracks_ = std::move(next);
  int slot = model.detected_fingertips;
  for (const Track& t : tracks_) {
    if (t.missed == 0 || slot >= HandModel::kFingertips) continue;
    Keypoint k = t.last;
    k.held = true;
    model.fingertips[slot++] = k;
  }
}

}  // namespace hf::fingertip
