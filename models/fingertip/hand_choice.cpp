#include "models/fingertip/hand_choice.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>

namespace hf::fingertip {

double median_blob_depth_mm(const HandBlob& blob, const PixelCloud& cloud) {
  std::vector<float> z;
  z.reserve(static_cast<std::size_t>(blob.pixel_count));
  for (int v = 0; v < blob.mask.rows; ++v)
    for (int u = 0; u < blob.mask.cols; ++u)
      if (blob.mask.at<std::uint8_t>(v, u)) z.push_back(cloud.depth_mm(u, v));
  if (z.empty()) return 0;
  std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end());
  return z[z.size() / 2];
}

double base_width_mm(const HandBlob& blob, const PixelCloud& cloud) {
  std::vector<Eigen::Vector3d> pts;
  for (int v = 0; v < blob.base.rows; ++v)
    for (int u = 0; u < blob.base.cols; ++u)
      if (blob.base.at<std::uint8_t>(v, u)) pts.push_back(cloud.at(u, v).cast<double>());
  if (pts.size() < 2) return 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d axis = eig.eigenvectors().col(2);  // largest eigenvalue last
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : pts) {
    const double t = axis.dot(p - mean);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return hi - lo;
}

int choose_hand(std::vector<BlobChoiceRecord>& blobs, const ChoiceSettings& s, double confidence_threshold,
                bool has_classifier, const std::optional<Eigen::Vector3d>& previous_palm_mm) {
  double nearest_mm = std::numeric_limits<double>::infinity();
  for (BlobChoiceRecord& b : blobs) {
    b.near_previous_hand = previous_palm_mm && (b.palm_center_mm - *previous_palm_mm).norm() <= s.prior_gate_mm;
    // The previous hand's prior also lowers the bar where the hand was (hysteresis of a tracker).
    const double bar = confidence_threshold - (b.near_previous_hand ? s.prior_weight : 0.0);
    b.classifier_passes = !has_classifier || b.confidence >= bar;
    b.palm_in_range = !s.use_cues || (b.palm_radius_mm >= s.min_palm_radius_mm && b.palm_radius_mm <= s.max_palm_radius_mm);
    b.base_forearm_wide = !s.use_cues || (b.base_width_mm >= s.min_base_width_mm && b.base_width_mm <= s.max_base_width_mm);
    if (b.candidate()) nearest_mm = std::min(nearest_mm, b.median_depth_mm);
  }
  int chosen = -1;
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    BlobChoiceRecord& b = blobs[i];
    if (!b.candidate()) continue;
    b.score = b.confidence - s.nearness_weight * (b.median_depth_mm - nearest_mm) / 100.0 +
              (b.near_previous_hand ? s.prior_weight : 0.0);
    if (chosen < 0 || b.score > blobs[chosen].score ||
        (b.score == blobs[chosen].score && b.pixel_count > blobs[chosen].pixel_count))
      chosen = static_cast<int>(i);
  }
  return chosen;
}

}  // namespace hf::fingertip
