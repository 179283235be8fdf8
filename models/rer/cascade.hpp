#pragma once
// The RER's cascade (guided-optimisation paper §6, Eq. 8–9): K tiers, each a PCA of the features
// read at the current estimate and a ridge regressor of the residual,
//   φ^k = P^kᵀ (x(H^k) − μ^k),   ΔH^k = R^k φ^k + b^k,   H^{k+1} = H^k + s · ΔH^k,
// s the fractional step (paper: half of each update), the features re-read at H^{k+1} for the next
// tier. Training fits tier k on the residuals H* − H^k of every sample, then moves every sample by
// the tier's own (fractional) prediction before fitting tier k + 1, so each tier learns what the
// ones before it leave.
//
// The features come from a FeatureReader: given the states (S × N, one sample a column) and the
// indices of some samples, it returns their features (one a row). The depth features of a frame
// (depth_features.hpp) are one; a linear map of the residual is another (the tests').
#include "datasets/core/error.hpp"
#include "models/rer/block_products.hpp"
#include "models/rer/pca.hpp"
#include "models/rer/rer_settings.hpp"
#include "models/rer/ridge_regression.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <concepts>
#include <cstddef>
#include <vector>

namespace hf::rer {

template <typename R>
concept FeatureReader = requires(R& r, const Eigen::MatrixXd& states, const std::vector<std::size_t>& samples) {
  { r(states, samples) } -> std::convertible_to<Eigen::MatrixXf>;
};

struct Tier {
  Pca pca;
  RidgeRegressor ridge;
  // The tier folded into one affine map of the raw features, ΔH = W x + c (W = R Pᵀ, c = b − W μ),
  // what prediction uses (one S × D product instead of two).
  Eigen::MatrixXf w;
  Eigen::VectorXf c;
  void fold();
};

struct TierReport {
  Eigen::Index components = 0;
  double kept_variance = 0;
  double mean_residual_before = 0, mean_residual_after = 0;  // mean over samples of |H* − H| (all S values)
};

// The samples the PCA of a tier is fitted on: at most `max` of `n`, evenly spaced.
std::vector<std::size_t> pca_sample_indices(std::size_t n, int max);

double mean_abs(const Eigen::MatrixXd& m);

// Trains settings.tiers tiers from `start` towards `truth` (both S × N). Throws hf::core::Error for
// mismatched sizes or fewer than two samples.
template <FeatureReader Reader>
std::vector<Tier> train_cascade(const Eigen::MatrixXd& start, const Eigen::MatrixXd& truth, Reader& read, const CascadeSettings& s,
                                std::vector<TierReport>* reports = nullptr) {
  const auto n = static_cast<std::size_t>(start.cols());
  if (start.rows() != truth.rows() || start.cols() != truth.cols() || n < 2)
    throw core::Error("RER cascade: start and truth states must agree in size, with at least two samples");
  Eigen::MatrixXd states = start;
  std::vector<Tier> tiers;
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  for (int k = 0; k < s.tiers; ++k) {
    Tier t;
    t.pca = fit_pca(read(states, pca_sample_indices(n, s.pca_max_samples)), s.variance_kept);
    t.pca.basis = t.pca.basis.cast<float>().cast<double>();  // the precision the model file stores it at
    // Project every sample, a chunk of features at a time (the raw features are never all held).
    Eigen::MatrixXd phi(static_cast<Eigen::Index>(n), t.pca.components());
    constexpr std::size_t kChunk = 2048;
    for (std::size_t first = 0; first < n; first += kChunk) {
      const std::vector<std::size_t> chunk(all.begin() + static_cast<std::ptrdiff_t>(first),
                                           all.begin() + static_cast<std::ptrdiff_t>(std::min(n, first + kChunk)));
      const Eigen::MatrixXd x = Eigen::MatrixXf(read(states, chunk)).cast<double>();
      const Eigen::MatrixXd centred_t = (x.rowwise() - t.pca.mean.transpose()).transpose();
      phi.middleRows(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(chunk.size())) = transpose_times(centred_t, t.pca.basis);
    }
    const Eigen::MatrixXd residual = (truth - states).transpose();
    t.ridge = fit_ridge(phi, residual, s.ridge_lambda);
    const Eigen::MatrixXd update = (transpose_times(phi.transpose(), t.ridge.r.transpose()).rowwise() + t.ridge.b.transpose()).transpose();
    TierReport rep;
    rep.components = t.pca.components();
    rep.kept_variance = t.pca.kept_fraction();
    rep.mean_residual_before = mean_abs(residual);
    states += s.step_fraction * update;
    rep.mean_residual_after = mean_abs(truth - states);
    if (reports) reports->push_back(rep);
    t.fold();
    tiers.push_back(std::move(t));
  }
  return tiers;
}

}  // namespace hf::rer
