#pragma once
// The synthetic open hand the fingertip tests share: CVAR's hands are large at their working
// distance, so the synthetic hand is scaled to match.
#include "labeling/fingertip_scenes/synthetic_hand.hpp"

namespace hf::fingertip::test {

inline labeling::SyntheticHandPose cvar_sized_open_hand() {
  labeling::SyntheticHandPose p;
  p.palm_center_mm = {0, -30, 520};
  p.scale = 1.25;
  return p;
}

}  // namespace hf::fingertip::test
