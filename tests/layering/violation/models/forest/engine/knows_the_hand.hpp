#pragma once
// Fixture of the layering check: the forest engine must not know the problems it is applied to.
#include "models/forest/hand_parts/hand_part_forest.hpp"
