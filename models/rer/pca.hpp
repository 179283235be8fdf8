#pragma once
// Principal component analysis of the RER's concatenated features (guided-optimisation paper §6):
// φ = Pᵀ (x − μ), P the fewest leading principal directions whose variances sum to at least
// `variance_kept` of the total variance of the fitting samples (paper: 95 %).
//
// Solver: Eigen's SelfAdjointEigenSolver (tridiagonalisation + implicit symmetric QR), on the
// covariance XᶜᵀXᶜ when the feature dimension D is at most the sample count M, else on the Gram
// matrix XᶜXᶜᵀ (dual PCA: direction w_i = Xᶜᵀ v_i / sqrt(μ_i)), so the cost is min(D, M)³ and the
// memory min(D, M)². Both products by block_products.hpp (the same bytes on any thread count).
#include <Eigen/Core>

namespace hf::rer {

struct Pca {
  Eigen::VectorXd mean;    // μ, D
  Eigen::MatrixXd basis;   // P, D × c, orthonormal columns by decreasing variance
  Eigen::VectorXd variance;  // the kept components' variances, c
  double total_variance = 0;  // of the fitting samples, all components

  Eigen::Index components() const { return basis.cols(); }
  double kept_fraction() const { return total_variance > 0 ? variance.sum() / total_variance : 1.0; }
};

// `samples`: M × D, one sample a row, M ≥ 2. Throws hf::core::Error for fewer than two samples or
// non-finite values. A set without variance keeps one (arbitrary) direction.
Pca fit_pca(const Eigen::MatrixXf& samples, double variance_kept);

}  // namespace hf::rer
