#pragma once
// Fixture of the layering check: the ground floor reaching up to a model family must be refused.
#include "datasets/core/error.hpp"
#include "models/fingertip/hand_model.hpp"
