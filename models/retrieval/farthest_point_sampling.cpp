#include "models/retrieval/farthest_point_sampling.hpp"

#include "datasets/core/error.hpp"
#include "models/hand/hand_pose.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace hf::retrieval {

namespace {
Eigen::Quaterniond rotation_of(const Eigen::Ref<const Eigen::VectorXf>& p) {
  const Eigen::Vector3d aa(p(3), p(4), p(5));
  const double angle = aa.norm();
  return angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, aa / angle)) : Eigen::Quaterniond::Identity();
}

double squared_distance(const float* a, const Eigen::Quaterniond& qa, const float* b, const Eigen::Quaterniond& qb) {
  double s = 0;
  for (int k = hand::kGlobalDofs; k < hand::kPoseDofs; ++k) {
    const double d = static_cast<double>(a[k]) - b[k];
    s += d * d;
  }
  const double c = std::min(1.0, std::fabs(qa.dot(qb)));
  const double angle = 2 * std::acos(c);
  return (s + 3 * angle * angle) / (hand::kArticulationDofs + 3);
}
}  // namespace

double joint_angle_rms_distance(const Eigen::Ref<const Eigen::VectorXf>& a, const Eigen::Ref<const Eigen::VectorXf>& b) {
  const Eigen::VectorXf ca = a, cb = b;
  return std::sqrt(squared_distance(ca.data(), rotation_of(a), cb.data(), rotation_of(b)));
}

std::vector<std::uint32_t> farthest_point_sample(const Eigen::MatrixXf& poses, std::size_t count) {
  if (poses.cols() != hand::kPoseDofs) throw core::Error("farthest-point sampling needs 26-DoF poses");
  const auto n = static_cast<std::size_t>(poses.rows());
  count = std::min(count, n);
  std::vector<std::uint32_t> chosen;
  if (count == 0) return chosen;
  const Eigen::Matrix<float, Eigen::Dynamic, hand::kPoseDofs, Eigen::RowMajor> rows = poses;
  std::vector<Eigen::Quaterniond> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = rotation_of(poses.row(static_cast<Eigen::Index>(i)).transpose());
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::uint32_t next = 0;
  while (chosen.size() < count) {
    chosen.push_back(next);
    const float* c = rows.row(next).data();
    const Eigen::Quaterniond qc = q[next];
    const auto N = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (N > 4096)
    for (std::ptrdiff_t i = 0; i < N; ++i)
      nearest[i] = std::min(nearest[i], squared_distance(rows.row(i).data(), q[i], c, qc));
    // The argmax in index order: the first of equal maxima, whatever the thread count.
    double best = -1;
    for (std::size_t i = 0; i < n; ++i)
      if (nearest[i] > best) best = nearest[i], next = static_cast<std::uint32_t>(i);
  }
  return chosen;
}

}  // namespace hf::retrieval
