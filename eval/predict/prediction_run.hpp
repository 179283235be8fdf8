#pragma once
// The one driver of hf-predict: runs any Predictor over the input frames and writes
//   - the HDF5 predictions hf-eval reads (eval/prediction_file.hpp), in the data's joint layout,
//   - optionally the same joints as community-format text (one frame per line, J x (u, v, d), nan
//     where a joint is not predicted),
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
};

// Same predictor settings and input: the same bytes in every output on any thread count. Throws
// hf::core::Error for a missing output path, a label pack asked of a family that labels no pixels, or a
// prediction that breaks the Predictor contract (joints of another layout size, labels of another
// image size).
PredictionSummary run_prediction(Predictor& predictor, const PredictionInput& input, const PredictionOutputs& outputs);

}  // namespace hf::predict
