// Quaternion averaging with sign consistency (layer 2's leaf Gaussians) and the leaf clusters.
#include "models/hso/leaf_clusters.hpp"
#include "models/hso/quaternion_average.hpp"

#include <gtest/gtest.h>
#include <cmath>

namespace hf::hso {
namespace {

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double angle_rad) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, axis.normalized())); }

TEST(QuaternionAverage, SignFlipsDoNotChangeTheMean) {
  const Eigen::Quaterniond centre = about({0.3, -1, 0.2}, 2.0);
  std::vector<Eigen::Quaterniond> qs, flipped;
  for (int k = 0; k < 6; ++k) {
    const Eigen::Quaterniond q = centre * about({std::cos(k), std::sin(k), 0.5}, 0.1 * ((k % 3) - 1));
    qs.push_back(q);
    Eigen::Quaterniond f = q;
    if (k % 2) f.coeffs() = -f.coeffs();
    flipped.push_back(f);
  }
  const Eigen::Quaterniond a = average_quaternions(qs), b = average_quaternions(flipped);
  EXPECT_NEAR(std::fabs(a.coeffs().dot(b.coeffs())), 1.0, 1e-12);
  EXPECT_LT(a.angularDistance(centre), 0.1);
  EXPECT_GE(a.w(), 0.0);
  EXPECT_NEAR(a.norm(), 1.0, 1e-12);
}

TEST(QuaternionAverage, OppositeSignsOfOneRotationAverageToIt) {
  const Eigen::Quaterniond q = about({0, 0, 1}, 3.0);  // w ≈ 0.07: near the hemisphere border
  Eigen::Quaterniond minus = q;
  minus.coeffs() = -minus.coeffs();
  const std::vector<Eigen::Quaterniond> qs = {q, minus, q, minus};
  // The plain component mean is zero here; the sign-consistent one is the rotation itself.
  EXPECT_NEAR((q.coeffs() + minus.coeffs()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(average_quaternions(qs).angularDistance(q), 0.0, 1e-9);
}

TEST(QuaternionAverage, AlignedMembersShareTheMeansHemisphere) {
  const Eigen::Quaterniond q = about({1, 0, 0}, 1.0);
  Eigen::Quaterniond minus = q;
  minus.coeffs() = -minus.coeffs();
  const std::vector<Eigen::Quaterniond> qs = {q, minus};
  for (const Eigen::Quaterniond& a : aligned_to(qs, q)) EXPECT_GT(a.coeffs().dot(q.coeffs()), 0.99);
}

TEST(LeafClusters, TwoSeparateGroupsMakeTwoWeightedClusters) {
  // 6 samples near ζ = (0, 0, 0) with θ = 0.1, 3 near (100, 0, 0) with θ = 0.5 (±0.01).
  std::vector<float> zeta, theta;
  for (int i = 0; i < 9; ++i) {
    const bool far = i % 3 == 2;
    const float jitter = static_cast<float>(i % 2) - 0.5f;
    zeta.insert(zeta.end(), {far ? 100.f + jitter : jitter, 0.f, 0.f});
    theta.insert(theta.end(), {far ? 0.5f + 0.01f * jitter * 2 : 0.1f, 1.f});
  }
  const std::vector<LeafCluster> c = cluster_leaf(zeta, theta, 3, 2, false, {});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].weight, 6.0 / 9.0, 1e-6);
  EXPECT_NEAR(c[1].weight, 3.0 / 9.0, 1e-6);
  EXPECT_NEAR(c[0].zeta_mm[0], 0.0, 0.5);
  EXPECT_NEAR(c[1].zeta_mm[0], 100.0, 0.5);
  EXPECT_NEAR(c[0].theta_mean[0], 0.1, 1e-6);
  EXPECT_NEAR(c[1].theta_mean[0], 0.5, 0.01);
  EXPECT_NEAR(c[0].theta_std[0], 0.0, 1e-6);
  EXPECT_GT(c[1].theta_std[0], 0.0);
  EXPECT_NEAR(c[0].theta_std[1], 0.0, 1e-6);
}

TEST(LeafClusters, KeepsTheLargestAndRenormalises) {
  std::vector<float> zeta, theta;
  for (int g = 0; g < 4; ++g)
    for (int k = 0; k <= g; ++k) zeta.insert(zeta.end(), {100.f * g, 0.f, 0.f}), theta.push_back(static_cast<float>(g));
  LeafClustering s;
  s.max_clusters = 2;
  const std::vector<LeafCluster> c = cluster_leaf(zeta, theta, 3, 1, false, s);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FLOAT_EQ(c[0].theta_mean[0], 3.f);
  EXPECT_FLOAT_EQ(c[1].theta_mean[0], 2.f);
  EXPECT_NEAR(c[0].weight + c[1].weight, 1.0, 1e-6);
  EXPECT_NEAR(c[0].weight, 4.0 / 7.0, 1e-6);
}

TEST(LeafClusters, QuaternionClusterMeanIgnoresSigns) {
  const Eigen::Quaterniond q = about({0, 1, 0}, 0.7);
  std::vector<float> zeta, theta;
  for (int k = 0; k < 4; ++k) {
    const double s = k % 2 ? -1 : 1;
    zeta.insert(zeta.end(), {0.f, 0.f, 0.f});
    theta.insert(theta.end(), {float(s * q.w()), float(s * q.x()), float(s * q.y()), float(s * q.z()), 1.f});
  }
  const std::vector<LeafCluster> c = cluster_leaf(zeta, theta, 3, 5, true, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].theta_mean[0], q.w(), 1e-6);
  EXPECT_NEAR(c[0].theta_mean[2], q.y(), 1e-6);
  for (int d = 0; d < 5; ++d) EXPECT_NEAR(c[0].theta_std[d], 0.0, 1e-6) << d;
}

}  // namespace
}  // namespace hf::hso
