#include "models/rer/pca.hpp"

#include "datasets/core/error.hpp"
#include "models/rer/block_products.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

namespace hf::rer {

Pca fit_pca(const Eigen::MatrixXf& samples, double variance_kept) {
  const Eigen::Index m = samples.rows(), d = samples.cols();
  if (m < 2) throw core::Error(fmt::format("PCA: needs at least 2 samples, not {}", m));
  if (!samples.allFinite()) throw core::Error("PCA: the samples hold non-finite values");
  Pca p;
  const Eigen::MatrixXd x = samples.cast<double>();
  p.mean = x.colwise().mean().transpose();
  const Eigen::MatrixXd centred = x.rowwise() - p.mean.transpose();
  const double dof = static_cast<double>(m - 1);

  Eigen::VectorXd eigenvalues;  // ascending, as variances
  Eigen::MatrixXd directions;   // D × r, matching
  if (d <= m) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(transpose_times(centred, centred) / dof);
    eigenvalues = solver.eigenvalues();
    directions = solver.eigenvectors();
  } else {
    const Eigen::MatrixXd ct = centred.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(transpose_times(ct, ct));
    eigenvalues = solver.eigenvalues() / dof;
    directions = solver.eigenvectors();  // M × M, in sample space; mapped to feature space below
  }
  eigenvalues = eigenvalues.cwiseMax(0.0);
  p.total_variance = eigenvalues.sum();
  const Eigen::Index r = eigenvalues.size();
  Eigen::Index keep = 1;
  double sum = eigenvalues(r - 1);
  while (keep < r && sum < variance_kept * p.total_variance) sum += eigenvalues(r - 1 - keep), ++keep;
  p.variance.resize(keep);
  p.basis.resize(d, keep);
  for (Eigen::Index i = 0; i < keep; ++i) {
    const Eigen::Index c = r - 1 - i;
    p.variance(i) = eigenvalues(c);
    if (d <= m) {
      p.basis.col(i) = directions.col(c);
    } else {
      Eigen::VectorXd w = centred.transpose() * directions.col(c);
      const double n = w.norm();
      p.basis.col(i) = n > 0 ? Eigen::VectorXd(w / n) : Eigen::VectorXd::Unit(d, i % d);
    }
  }
  return p;
}

}  // namespace hf::rer
