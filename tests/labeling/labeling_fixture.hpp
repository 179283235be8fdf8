#pragma once
// The right hand rig, loaded once for all labelling tests.
#include "labeling/hand_renderer.hpp"
#include "models/hand/hand_kinematics.hpp"

#include <memory>

namespace hf::test {

inline std::shared_ptr<const HandKinematics> right_hand() {
  static const auto k = std::make_shared<const HandKinematics>(std::make_shared<HandRig>(load_default_hand_rig()));
  return k;
}

}  // namespace hf::test
