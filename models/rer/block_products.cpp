#include "models/rer/block_products.hpp"

#include <algorithm>

namespace hf::rer {

Eigen::MatrixXd transpose_times(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd out(a.cols(), b.cols());
  constexpr Eigen::Index kBlock = 32;
  const Eigen::Index blocks = (b.cols() + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(dynamic)
  for (Eigen::Index k = 0; k < blocks; ++k) {
    const Eigen::Index first = k * kBlock, n = std::min(kBlock, b.cols() - first);
    out.middleCols(first, n).noalias() = a.transpose() * b.middleCols(first, n);
  }
  return out;
}

}  // namespace hf::rer
