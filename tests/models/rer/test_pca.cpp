// The PCA keeps the fewest components whose variance reaches the stated fraction, on either solver
// path (covariance when D ≤ M, Gram matrix when D > M), and both paths agree.
#include "models/rer/pca.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/random_stream.hpp"

#include <gtest/gtest.h>

namespace hf::rer {
namespace {

// M samples in D dimensions with independent components of standard deviations 10, 5, 2.5, 1.25, …
Eigen::MatrixXf samples(int m, int d, std::uint64_t seed) {
  core::RandomStream r = core::RandomStream::derive(seed, 0, core::StreamPurpose::kInference, 1);
  Eigen::MatrixXf x(m, d);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < d; ++j) x(i, j) = static_cast<float>(r.normal(3.0 * j, 10.0 / (1 << std::min(j, 20))));
  return x;
}

double variance_fraction_of_first(const Pca& p, Eigen::Index k) { return p.variance.head(k).sum() / p.total_variance; }

TEST(RerPca, KeepsTheFewestComponentsReachingTheStatedVariance) {
  for (const int d : {8, 400}) {  // 8 ≤ M = 300: covariance; 400 > M: Gram matrix
    const Eigen::MatrixXf x = samples(300, d, 3);
    for (const double kept : {0.5, 0.9, 0.95, 0.99}) {
      const Pca p = fit_pca(x, kept);
      EXPECT_GE(p.kept_fraction(), kept) << d << " " << kept;
      if (p.components() > 1) {
        EXPECT_LT(variance_fraction_of_first(p, p.components() - 1), kept);
      }
      // Orthonormal directions, variances in decreasing order.
      EXPECT_LT((p.basis.transpose() * p.basis - Eigen::MatrixXd::Identity(p.components(), p.components())).cwiseAbs().maxCoeff(), 1e-9);
      for (Eigen::Index i = 1; i < p.components(); ++i) EXPECT_GE(p.variance(i - 1), p.variance(i));
    }
  }
  // Variances 100, 25, 6.25, 1.56, … (total 133.3): 90 % needs two (0.9375), 95 % three (0.984).
  EXPECT_EQ(fit_pca(samples(4000, 8, 4), 0.90).components(), 2);
  const Pca p = fit_pca(samples(4000, 8, 4), 0.95);
  EXPECT_EQ(p.components(), 3);
  EXPECT_NEAR(p.variance(0), 100, 6);
  EXPECT_NEAR(p.mean(1), 3, 0.3);
}

TEST(RerPca, CovarianceAndGramPathsAgree) {
  // Column 29 has a standard deviation of 10 / 2^20: dropping it changes no variance that matters,
  // and turns the Gram path (D = 30 > M = 29) into the covariance path (D = M = 29).
  const Eigen::MatrixXf x = samples(29, 30, 5);
  const Pca gram = fit_pca(x, 0.99), covariance = fit_pca(x.leftCols(29), 0.99);
  ASSERT_EQ(gram.components(), covariance.components());
  for (Eigen::Index i = 0; i < gram.components(); ++i) {
    EXPECT_NEAR(gram.variance(i), covariance.variance(i), 1e-6 * gram.variance(0));
    EXPECT_NEAR(std::abs(gram.basis.col(i).head(29).dot(covariance.basis.col(i))), 1.0, 1e-6);
  }
}

TEST(RerPca, RefusesTooFewOrNonFiniteSamples) {
  EXPECT_THROW(fit_pca(Eigen::MatrixXf::Ones(1, 3), 0.95), core::Error);
  Eigen::MatrixXf x = samples(10, 3, 1);
  x(2, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(fit_pca(x, 0.95), core::Error);
}

}  // namespace
}  // namespace hf::rer
