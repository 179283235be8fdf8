#pragma once
// One tier's linear regressor (guided-optimisation paper §6, Eq. 8–9): ΔH = R φ + b, fitted by
// ridge regression on the centred samples,
//   R = Yᶜᵀ Φᶜ (Φᶜᵀ Φᶜ + λ I)⁻¹,   b = ȳ − R φ̄,
// solved by Eigen's LDLT of the c × c normal matrix (products by block_products.hpp).
#include <Eigen/Core>

namespace hf::rer {

struct RidgeRegressor {
  Eigen::MatrixXd r;  // outputs × inputs
  Eigen::VectorXd b;  // outputs
  Eigen::VectorXd apply(const Eigen::VectorXd& phi) const { return r * phi + b; }
};

// `phi`: N × c inputs, `y`: N × outputs targets, one sample a row. Throws hf::core::Error for
// fewer than two samples, mismatched rows, non-finite values or a normal matrix LDLT cannot solve.
RidgeRegressor fit_ridge(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& y, double lambda);

}  // namespace hf::rer
