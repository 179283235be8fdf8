#pragma once
// One hf-eval run in-process: read the ground truth and every method's predictions, check that
// their frames correspond, and evaluate each method (nothing is written here; see
// eval_outputs.hpp).
#include "datasets/ground_truth.hpp"
#include "eval/eval_config.hpp"
#include "eval/fingertip_visibility.hpp"
#include "eval/method_evaluation.hpp"

#include <vector>

namespace hf::eval {

struct EvalRun {
  EvalConfig config;
  datasets::GroundTruth gt;
  std::vector<MethodEvaluation> methods;  // in the order of config.methods
  std::vector<datasets::PoseSet> predictions;  // per method: its evaluated frames, in the ground truth's joint set
};

// Throws hf::core::Error for unreadable or malformed inputs and for a method whose frame count differs
// from the ground truth's (or from its stated frame range): the message says how to restrict it.
EvalRun run_evaluation(const EvalConfig& config);

// Evaluates already loaded predictions against `gt` (the frame checks of run_evaluation).
MethodEvaluation evaluate_predictions(const MethodSpec& spec, const datasets::PoseSet& predictions, const datasets::GroundTruth& gt,
                                      const EvalConfig& config, const FingertipVisibility* visibility);

// Joint names of the subset: each name, with "fingertips" expanded to the joint set's five tips.
std::vector<std::string> expand_joint_subset(const std::vector<std::string>& names, const std::string& joint_set);

}  // namespace hf::eval
