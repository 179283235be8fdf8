#pragma once
// A two-tree hand-part forest built by hand (no training): the smallest valid runtime file, whose
// bytes the hostile-file tests corrupt field by field.
#include "models/forest/hand_parts/hand_part_forest.hpp"

#include <string>

namespace hf::runtime::testing {

forest::HandPartForest hand_built_forest();
// hand_built_forest() as runtime file bytes, with the default labelling and no training camera.
std::string hand_built_runtime_bytes();

}  // namespace hf::runtime::testing
