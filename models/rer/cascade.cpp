#include "models/rer/cascade.hpp"

namespace hf::rer {

void Tier::fold() {
  const Eigen::MatrixXd wd = transpose_times(ridge.r.transpose(), pca.basis.transpose());
  w = wd.cast<float>();
  c = (ridge.b - wd * pca.mean).cast<float>();
}

std::vector<std::size_t> pca_sample_indices(std::size_t n, int max) {
  const std::size_t m = std::min(n, static_cast<std::size_t>(std::max(2, max)));
  std::vector<std::size_t> out(m);
  for (std::size_t i = 0; i < m; ++i) out[i] = i * n / m;
  return out;
}

double mean_abs(const Eigen::MatrixXd& m) { return m.size() ? m.cwiseAbs().mean() : 0.0; }

}  // namespace hf::rer
