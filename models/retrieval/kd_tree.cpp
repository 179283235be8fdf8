#include "models/retrieval/kd_tree.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <flann/flann.hpp>

namespace hf::retrieval {

struct KdTree::Impl {
  std::vector<float> data;  // row-major n × D, owned (FLANN keeps a pointer)
  std::size_t n = 0;
  int d = 0;
  std::unique_ptr<flann::Index<flann::L2<float>>> index;
};

KdTree::KdTree(const Eigen::MatrixXf& points) : impl_(std::make_unique<Impl>()) {
  impl_->n = static_cast<std::size_t>(points.rows());
  impl_->d = static_cast<int>(points.cols());
  if (impl_->n == 0 || impl_->d == 0) throw core::Error("kd-tree: no points");
  impl_->data.resize(impl_->n * impl_->d);
  for (std::size_t r = 0; r < impl_->n; ++r)
    for (int c = 0; c < impl_->d; ++c) impl_->data[r * impl_->d + c] = points(static_cast<Eigen::Index>(r), c);
  flann::Matrix<float> m(impl_->data.data(), impl_->n, impl_->d);
  impl_->index = std::make_unique<flann::Index<flann::L2<float>>>(m, flann::KDTreeSingleIndexParams(12));
  impl_->index->buildIndex();
}

KdTree::~KdTree() = default;
KdTree::KdTree(KdTree&&) noexcept = default;
KdTree& KdTree::operator=(KdTree&&) noexcept = default;

std::size_t KdTree::size() const { return impl_->n; }
int KdTree::dimension() const { return impl_->d; }

std::vector<Neighbour> KdTree::nearest(const float* query, int k) const {
  const int K = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(k, 0)), impl_->n));
  if (K == 0) return {};
  std::vector<float> q(query, query + impl_->d);
  std::vector<std::size_t> idx(K);
  std::vector<float> dist(K);
  flann::Matrix<float> qm(q.data(), 1, impl_->d);
  flann::Matrix<std::size_t> im(idx.data(), 1, K);
  flann::Matrix<float> dm(dist.data(), 1, K);
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED, 0.0f, true);
  params.cores = 1;
  impl_->index->knnSearch(qm, im, dm, K, params);
  std::vector<Neighbour> out(K);
  for (int i = 0; i < K; ++i) out[i] = {static_cast<std::uint32_t>(idx[i]), dist[i]};
  std::stable_sort(out.begin(), out.end(), [](const Neighbour& a, const Neighbour& b) {
    return a.distance_sq < b.distance_sq || (a.distance_sq == b.distance_sq && a.index < b.index);
  });
  return out;
}

}  // namespace hf::retrieval
