#pragma once
// The frames a person should look at first: a method's evaluated frames ranked by their largest
// joint error (the worst-case metric of the max-error success curve). Frames where a joint has no
// prediction (+inf) are counted apart, not ranked: there is nothing to draw for the missing joint,
// and a method that predicts only fingertips would otherwise fill the list with them.
#include "eval/method_evaluation.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace hf::eval {

struct WorstFrame {
  std::size_t evaluated_index = 0;  // into the method's evaluated frames
  std::size_t frame = 0;            // into the whole ground truth (frames.begin + evaluated_index)
  double max_error_mm = 0, mean_error_mm = 0;
  int worst_joint = -1;             // index into the joint set
};

struct WorstFrames {
  std::vector<WorstFrame> frames;          // largest error first; ties keep frame order
  std::size_t frames_with_failed_joints = 0;
};

WorstFrames worst_frames(const MethodEvaluation& m, std::size_t count);

}  // namespace hf::eval
