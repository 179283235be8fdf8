#include "models/rer/ridge_regression.hpp"

#include "datasets/core/error.hpp"
#include "models/rer/block_products.hpp"

#include <Eigen/Cholesky>
#include <fmt/format.h>

namespace hf::rer {

RidgeRegressor fit_ridge(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& y, double lambda) {
  if (phi.rows() < 2 || phi.rows() != y.rows())
    throw core::Error(fmt::format("ridge regression: {} input rows and {} target rows (at least 2, equal)", phi.rows(), y.rows()));
  if (!phi.allFinite() || !y.allFinite()) throw core::Error("ridge regression: non-finite inputs or targets");
  const Eigen::VectorXd phi_mean = phi.colwise().mean().transpose(), y_mean = y.colwise().mean().transpose();
  const Eigen::MatrixXd pc = phi.rowwise() - phi_mean.transpose(), yc = y.rowwise() - y_mean.transpose();
  Eigen::MatrixXd normal = transpose_times(pc, pc);
  normal.diagonal().array() += lambda;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
  if (ldlt.info() != Eigen::Success) throw core::Error("ridge regression: the normal matrix cannot be factorised");
  RidgeRegressor out;
  out.r = ldlt.solve(transpose_times(pc, yc)).transpose();
  if (!out.r.allFinite()) throw core::Error("ridge regression: singular normal matrix (set cascade.ridge_lambda above 0)");
  out.b = y_mean - out.r * phi_mean;
  return out;
}

}  // namespace hf::rer
