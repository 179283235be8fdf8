#include "models/hso/quaternion_average.hpp"

#include "datasets/core/error.hpp"

namespace hf::hso {

namespace {
Eigen::Vector4d sign_consistent_sum(std::span<const Eigen::Quaterniond> qs, const Eigen::Vector4d& reference) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (const Eigen::Quaterniond& q : qs) sum += q.coeffs().dot(reference) < 0 ? Eigen::Vector4d(-q.coeffs()) : q.coeffs();
  return sum;
}
}  // namespace

Eigen::Quaterniond average_quaternions(std::span<const Eigen::Quaterniond> qs) {
  if (qs.empty()) throw core::Error("quaternion average of no quaternion");
  Eigen::Vector4d mean = sign_consistent_sum(qs, qs.front().coeffs());
  if (mean.norm() > 1e-12) mean = sign_consistent_sum(qs, mean.normalized());
  if (mean.norm() < 1e-12) mean = qs.front().coeffs();
  Eigen::Quaterniond q;
  q.coeffs() = mean.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

std::vector<Eigen::Quaterniond> aligned_to(std::span<const Eigen::Quaterniond> qs, const Eigen::Quaterniond& mean) {
  std::vector<Eigen::Quaterniond> out(qs.begin(), qs.end());
  for (Eigen::Quaterniond& q : out)
    if (q.coeffs().dot(mean.coeffs()) < 0) q.coeffs() = -q.coeffs();
  return out;
}

}  // namespace hf::hso
