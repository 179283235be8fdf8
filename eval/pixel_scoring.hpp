#pragma once
// The hand-part forest scored on a set of scattered pixels: Eq. (5) on Eq. (4) at every sample (no
// posterior filter: the samples are not neighbours), tallied against the samples' own labels.
#include "eval/confusion_matrix.hpp"
#include "models/forest/hand_parts/hand_part_forest.hpp"
#include "models/forest/hand_parts/pixel_training_set.hpp"

namespace hf::eval {

ConfusionMatrix score_pixel_samples(const forest::HandPartForest& forest, const forest::PixelTrainingSet& set);

}  // namespace hf::eval
