#include "eval/joint_errors.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace hf::eval {

JointErrors joint_errors(const datasets::PoseSet& gt, const datasets::PoseSet& pred) {
  if (gt.size() != pred.size())
    throw core::Error(fmt::format("{} ground-truth frames but {} predicted frames", gt.size(), pred.size()));
  if (gt.joint_count != pred.joint_count)
    throw core::Error(fmt::format("ground truth has {} joints ({}) but the prediction {} ({})", gt.joint_count, gt.joint_set,
                            pred.joint_count, pred.joint_set));
  JointErrors out;
  out.joint_count = gt.joint_count;
  out.error_mm.resize(gt.valid.size());
  const double* g = gt.xyz_mm.data();
  const double* p = pred.xyz_mm.data();
  for (std::size_t k = 0; k < gt.valid.size(); ++k) {
    if (!gt.valid[k]) {
      out.error_mm[k] = std::numeric_limits<double>::quiet_NaN();
    } else if (!pred.valid[k]) {
      out.error_mm[k] = kMissingPredictionError;
    } else {
      const double dx = g[3 * k] - p[3 * k], dy = g[3 * k + 1] - p[3 * k + 1], dz = g[3 * k + 2] - p[3 * k + 2];
      const double e = std::sqrt(dx * dx + dy * dy + dz * dz);
      out.error_mm[k] = std::isfinite(e) ? e : kMissingPredictionError;
    }
  }
  return out;
}

namespace {
// Mean (average = true) or largest evaluated joint error of every frame.
std::vector<double> per_frame(const JointErrors& e, const std::vector<int>& joints, bool average) {
  std::vector<double> out(e.frame_count());
  for (std::size_t f = 0; f < out.size(); ++f) {
    const double* row = e.error_mm.data() + f * e.joint_count;
    double sum = 0, largest = 0;
    int n = 0;
    for (int j : joints) {
      const double v = row[j];
      if (std::isnan(v)) continue;
      sum += v;
      largest = std::max(largest, v);
      ++n;
    }
    out[f] = n == 0 ? std::numeric_limits<double>::quiet_NaN() : average ? sum / n : largest;
  }
  return out;
}
}  // namespace

std::vector<double> frame_mean_error_mm(const JointErrors& e, const std::vector<int>& joints) {
  return per_frame(e, joints, true);
}

std::vector<double> frame_max_error_mm(const JointErrors& e, const std::vector<int>& joints) {
  return per_frame(e, joints, false);
}

}  // namespace hf::eval
