#pragma once
// The right hand rig, loaded once for all labelling tests.
#include "labeling/hand_renderer.hpp"
#include "models/hand/hand_kinematics.hpp"

#include <memory>

namespace hf::labeling::test {

inline std::shared_ptr<const hand::HandKinematics> right_hand() {
  static const auto k = std::make_shared<const hand::HandKinematics>(std::make_shared<hand::HandRig>(hand::load_default_hand_rig()));
  return k;
}

}  // namespace hf::labeling::test
