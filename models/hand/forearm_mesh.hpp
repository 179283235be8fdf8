#pragma once
// The bundled hand asset ends at the wrist. A generated forearm (a tapered elliptical tube with
// closed ends, rigidly skinned to the wrist joint and labelled HandPart::kForearm) gives synthetic
// images the forearm pixels that real frames have.
#include "models/hand/hand_rig.hpp"

namespace hf::hand {

// Appends the forearm's vertices and triangles after the hand's. Its axis runs from the middle
// finger's MCP through the wrist joint; its cross-section spans the index-to-pinky direction
// (width) and the dorsal direction (thickness).
void append_forearm(HandRig& rig, const RigLoadOptions::Forearm& settings);

}  // namespace hf::hand
