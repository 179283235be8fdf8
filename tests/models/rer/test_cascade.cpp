// The cascade on a synthetic linear problem: features that are a known linear map A of the residual
// H* − H, so the exact regressor is A's left inverse. The cascade must recover it (R^k P^kᵀ A = I),
// predict held-out residuals, and shrink the residual by the fractional step per tier.
#include "models/rer/cascade.hpp"

#include "datasets/core/random_stream.hpp"

#include <gtest/gtest.h>

namespace hf::rer {
namespace {

struct LinearProblem {
  Eigen::MatrixXd a;  // D × S
  Eigen::MatrixXd start, truth;  // S × N
};

LinearProblem make_problem(int s, int d, int n, std::uint64_t seed) {
  core::RandomStream r = core::RandomStream::derive(seed, 0, core::StreamPurpose::kInference, 0);
  LinearProblem p;
  p.a.resize(d, s);
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < s; ++j) p.a(i, j) = r.normal();
  p.start.resize(s, n);
  p.truth.resize(s, n);
  for (int c = 0; c < n; ++c)
    for (int j = 0; j < s; ++j) p.truth(j, c) = r.normal(0, 20), p.start(j, c) = p.truth(j, c) + r.normal(0, 5);
  return p;
}

// Features of sample i at state states.col(i): A (H*_i − H_i).
struct LinearReader {
  const LinearProblem* p;
  Eigen::MatrixXf operator()(const Eigen::MatrixXd& states, const std::vector<std::size_t>& samples) const {
    Eigen::MatrixXf out(static_cast<Eigen::Index>(samples.size()), p->a.rows());
    for (std::size_t r = 0; r < samples.size(); ++r) {
      const auto i = static_cast<Eigen::Index>(samples[r]);
      out.row(static_cast<Eigen::Index>(r)) = (p->a * (p->truth.col(i) - states.col(i))).transpose().cast<float>();
    }
    return out;
  }
};
static_assert(FeatureReader<LinearReader>);

TEST(RerCascade, RecoversAKnownLinearMap) {
  const LinearProblem p = make_problem(4, 30, 400, 7);
  LinearReader read{&p};
  CascadeSettings s;
  s.tiers = 3;
  s.step_fraction = 0.5;
  s.variance_kept = 0.999;
  s.ridge_lambda = 1e-9;
  std::vector<TierReport> reports;
  const std::vector<Tier> tiers = train_cascade(p.start, p.truth, read, s, &reports);
  ASSERT_EQ(tiers.size(), 3u);
  for (std::size_t k = 0; k < tiers.size(); ++k) {
    // The features span 4 dimensions: PCA keeps exactly those.
    EXPECT_EQ(tiers[k].pca.components(), 4);
    // The folded map W = R Pᵀ inverts A on its range (float precision of the stored basis).
    const Eigen::MatrixXd wa = tiers[k].w.cast<double>() * p.a;
    EXPECT_LT((wa - Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff(), 1e-4) << "tier " << k;
    EXPECT_LT(tiers[k].c.cwiseAbs().maxCoeff(), 1e-3);
    // Each tier takes half of the remaining residual.
    EXPECT_NEAR(reports[k].mean_residual_after / reports[k].mean_residual_before, 0.5, 1e-3);
  }
  // Held-out samples: three half steps leave an eighth of the residual.
  const LinearProblem q = make_problem(4, 30, 50, 8);
  Eigen::MatrixXd held = q.start;
  held.setZero();
  LinearProblem test = p;
  test.start = q.start, test.truth = q.truth;
  Eigen::MatrixXd states = q.start;
  for (const Tier& t : tiers) {
    const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(1);
    for (Eigen::Index c = 0; c < states.cols(); ++c) {
      const Eigen::VectorXd x = p.a * (q.truth.col(c) - states.col(c));
      states.col(c) += 0.5 * (t.w.cast<double>() * x + t.c.cast<double>());
    }
  }
  EXPECT_NEAR(mean_abs(q.truth - states) / mean_abs(q.truth - q.start), 0.125, 1e-3);
}

TEST(RerCascade, RefusesMismatchedStates) {
  const LinearProblem p = make_problem(3, 10, 20, 1);
  LinearReader read{&p};
  EXPECT_THROW(train_cascade(p.start, p.truth.leftCols(10), read, CascadeSettings{}), core::Error);
  EXPECT_THROW(train_cascade(p.start.leftCols(1), p.truth.leftCols(1), read, CascadeSettings{}), core::Error);
}

TEST(RerCascade, PcaSamplesAreEvenlySpacedAndCapped) {
  EXPECT_EQ(pca_sample_indices(10, 4), (std::vector<std::size_t>{0, 2, 5, 7}));
  EXPECT_EQ(pca_sample_indices(3, 100), (std::vector<std::size_t>{0, 1, 2}));
}

}  // namespace
}  // namespace hf::rer
