#include "eval/fingertip_accuracy.hpp"

#include "datasets/core/error.hpp"
#include "eval/hungarian_assignment.hpp"

#include <fmt/format.h>
#include <limits>

namespace hf::eval {

namespace {

template <typename Distance>
FingertipMatch match_with(const std::vector<Eigen::Vector3d>& gt, const std::vector<std::uint8_t>& visible,
                          const std::vector<Eigen::Vector3d>& pred, double radius_mm, FingertipMatching matching,
                          Distance&& distance) {
  if (gt.size() != visible.size())
    throw core::Error(fmt::format("fingertip matching: {} annotated tips but {} visibility flags", gt.size(), visible.size()));
  if (!(radius_mm > 0)) throw core::Error(fmt::format("fingertip matching: radius_mm must be positive, got {}", radius_mm));
  FingertipMatch out;
  out.matched_prediction.assign(gt.size(), -1);
  std::vector<int> rows;  // the visible tips
  for (std::size_t i = 0; i < gt.size(); ++i)
    if (visible[i]) rows.push_back(static_cast<int>(i));
  out.visible = static_cast<int>(rows.size());
  std::vector<int> cols;  // the predictions that exist
  for (std::size_t k = 0; k < pred.size(); ++k)
    if (pred[k].allFinite()) cols.push_back(static_cast<int>(k));

  if (matching == FingertipMatching::kByIndex) {
    if (pred.size() != gt.size())
      throw core::Error(fmt::format("fingertip matching by index: {} annotated tips but {} predicted", gt.size(), pred.size()));
    for (int i : rows)
      if (pred[i].allFinite() && distance(pred[i], gt[i]) <= radius_mm) {
        out.matched_prediction[i] = i;
        ++out.correct;
      }
    return out;
  }
  if (rows.empty() || cols.empty()) return out;
  // Columns padded with "no prediction" so that every visible tip can be assigned.
  const int n = static_cast<int>(rows.size());
  const int m = std::max(n, static_cast<int>(cols.size()));
  const double miss = 1.0 + 2.0 * radius_mm * n;  // more than any sum of n in-radius distances
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(n, m, miss);
  for (int r = 0; r < n; ++r)
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const double d = distance(pred[cols[c]], gt[rows[r]]);
      if (d <= radius_mm) cost(r, static_cast<int>(c)) = d;
    }
  const std::vector<int> col_of = hungarian_assignment(cost);
  for (int r = 0; r < n; ++r) {
    const int c = col_of[r];
    if (c < static_cast<int>(cols.size()) && cost(r, c) <= radius_mm) {
      out.matched_prediction[rows[r]] = cols[c];
      ++out.correct;
    }
  }
  return out;
}

}  // namespace

FingertipMatch match_fingertips(const std::vector<Eigen::Vector3d>& gt, const std::vector<std::uint8_t>& visible,
                                const std::vector<Eigen::Vector3d>& pred, double radius_mm,
                                FingertipMatching matching) {
  return match_with(gt, visible, pred, radius_mm, matching,
                    [](const Eigen::Vector3d& p, const Eigen::Vector3d& g) { return (p - g).norm(); });
}

double image_plane_distance_mm(const Eigen::Vector3d& predicted_mm, const Eigen::Vector3d& truth_mm) {
  if (!(predicted_mm.z() > 0) || !(truth_mm.z() > 0)) return std::numeric_limits<double>::infinity();
  // The prediction's viewing ray met at the truth's depth: (x, y, z) * z_truth / z.
  return (predicted_mm * (truth_mm.z() / predicted_mm.z()) - truth_mm).norm();
}

FingertipMatch match_fingertips_image_plane(const std::vector<Eigen::Vector3d>& gt, const std::vector<std::uint8_t>& visible,
                                            const std::vector<Eigen::Vector3d>& pred, double radius_mm,
                                            FingertipMatching matching) {
  return match_with(gt, visible, pred, radius_mm, matching, image_plane_distance_mm);
}

}  // namespace hf::eval
