#pragma once
// Articulations from a few intuitive controls, and the canonical gestures built from them.
//
// A digit's curl c in [0, 1] flexes its three joints together: MCP c * 80 deg, PIP c * 100 deg and
// DIP = 2/3 PIP, the PIP-DIP coupling measured by Rijpkema & Girard (SIGGRAPH 1991). The thumb's curl
// flexes its MCP (c * 50 deg) and IP (c * 70 deg); its opposition o in [0, 1] swings the CMC across
// the palm (flexion o * 40 deg, abduction o * 15 deg). Spread s in [0, 1] fans the fingers apart
// (index +15, middle +2, ring -8, pinky -15 deg of abduction from the rig's rest spread).
#include "models/hand/hand_kinematics.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace hf::labeling {

struct HandShape {
  std::array<double, 5> curl{};  // thumb, index, middle, ring, pinky
  double thumb_opposition = 0;
  double spread = 0;
};

// Writes the 20 articulation angles of `shape` into pose.angles_rad (angles relative to the rig's
// bind where the rig has no anatomical zero: thumb CMC and abduction).
void apply_hand_shape(const hand::HandKinematics& kinematics, const HandShape& shape, hand::HandPose& pose);

// open, fist, pinch, point, count1 .. count5, ok, grasp.
const std::vector<std::string>& gesture_names();
// Throws hf::core::Error naming the gesture when unknown.
HandShape gesture_shape(std::string_view name);

}  // namespace hf::labeling
