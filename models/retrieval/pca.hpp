#pragma once
// Principal component analysis by the Gram matrix (n rows of dimension d, n ≤ d or not): the centred
// rows X, G = X Xᵀ, its leading eigenvectors v_k, the axes u_k = Xᵀ v_k / ‖Xᵀ v_k‖. Every sum runs in
// a fixed order (one output element per loop iteration), so the axes are the same bytes on any
// thread count. An axis's sign is fixed by making its largest-magnitude component positive.
#include <Eigen/Core>

namespace hf::retrieval {

struct Pca {
  Eigen::VectorXf mean;   // d
  Eigen::MatrixXf axes;   // d × D, orthonormal columns, by decreasing variance
  Eigen::VectorXf variance;  // D, the variance along each axis

  int input_dimension() const { return static_cast<int>(mean.size()); }
  int dimension() const { return static_cast<int>(axes.cols()); }
  // axesᵀ (x − mean)
  Eigen::VectorXf project(const Eigen::Ref<const Eigen::VectorXf>& x) const;
  // mean + axes c
  Eigen::VectorXf reconstruct(const Eigen::Ref<const Eigen::VectorXf>& c) const;
};

// The leading min(dimension, n − 1, d) components of the rows of `rows` (n × d, n ≥ 2).
Pca fit_pca(const Eigen::MatrixXf& rows, int dimension);

}  // namespace hf::retrieval
