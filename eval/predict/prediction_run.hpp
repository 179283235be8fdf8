#pragma once
// The one driver of hf-predict: runs any Predictor over the input frames and writes
//   - the HDF5 predictions hf-eval reads (eval/prediction_file.hpp), in the data's joint layout,
//   - optionally the same joints as community-format text: one frame per line, bare numbers, J x
//     (u, v, d) in the data's joint set or `text_joint_set`, nan where a joint is not predicted — the
//     shape of the published results files and of the community's evaluation scripts; the frame
//     names, one per line, in a side file when asked,
//   - optionally, for a family that labels pixels, the labels as a dataset pack (the data's depth,
//     the predicted parts, the predicted joints),
// and scores the predicted part labels against the data's own where both exist.
#include "eval/predict/prediction_input.hpp"
#include "eval/predict/prediction_summary.hpp"
#include "eval/predict/predictor.hpp"

#include <filesystem>

namespace hf::predict {

struct PredictionOutputs {
  std::filesystem::path predictions;  // HDF5 predictions (required)
  std::filesystem::path text;         // community text ("" = none)
  std::filesystem::path labels;       // label pack ("" = none)
  std::string text_joint_set;         // joint set of the text ("" = the data's; e.g. canonical, nyu14)
  std::filesystem::path text_frame_names;  // the text's frame names, one per line ("" = none)
};

// Same predictor settings and input: the same bytes in every output on any thread count. Throws
// hf::core::Error for a missing output path, a label pack asked of a family that labels no pixels, or a
// prediction that breaks the Predictor contract (joints of another layout size, labels of another
// image size).
PredictionSummary run_prediction(Predictor& predictor, const PredictionInput& input, const PredictionOutputs& outputs);

}  // namespace hf::predict
