#include "models/retrieval/pca.hpp"

#include "datasets/core/error.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <fmt/format.h>

namespace hf::retrieval {

Eigen::VectorXf Pca::project(const Eigen::Ref<const Eigen::VectorXf>& x) const { return axes.transpose() * (x - mean); }

Eigen::VectorXf Pca::reconstruct(const Eigen::Ref<const Eigen::VectorXf>& c) const { return mean + axes * c; }

Pca fit_pca(const Eigen::MatrixXf& rows, int dimension) {
  const Eigen::Index n = rows.rows(), d = rows.cols();
  if (n < 2 || d < 1 || dimension < 1) throw core::Error(fmt::format("PCA needs at least 2 rows and 1 component (got {} rows)", n));
  Pca p;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(d);
  for (Eigen::Index r = 0; r < n; ++r) mean += rows.row(r).transpose().cast<double>();
  mean /= static_cast<double>(n);
  // One centred row per column, contiguous, for the dot products of the Gram matrix.
  const Eigen::MatrixXd xt = (rows.cast<double>().rowwise() - mean.transpose()).transpose();
  Eigen::MatrixXd gram(n, n);
#pragma omp parallel for schedule(dynamic, 8)
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b <= a; ++b) gram(a, b) = gram(b, a) = xt.col(a).dot(xt.col(b));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  const int D = static_cast<int>(std::min<Eigen::Index>({dimension, n - 1, d}));
  p.mean = mean.cast<float>();
  p.axes.resize(d, D);
  p.variance.resize(D);
  for (int c = 0; c < D; ++c) {
    const Eigen::Index e = n - 1 - c;  // eigenvalues ascend
    Eigen::VectorXd axis = Eigen::VectorXd::Zero(d);
    for (Eigen::Index r = 0; r < n; ++r) axis += eig.eigenvectors()(r, e) * xt.col(r);
    const double norm = axis.norm();
    if (norm > 0) axis /= norm;
    Eigen::Index big = 0;
    axis.cwiseAbs().maxCoeff(&big);
    if (axis(big) < 0) axis = -axis;
    p.axes.col(c) = axis.cast<float>();
    p.variance(c) = static_cast<float>(std::max(0.0, eig.eigenvalues()(e)) / static_cast<double>(n - 1));
  }
  return p;
}

}  // namespace hf::retrieval
