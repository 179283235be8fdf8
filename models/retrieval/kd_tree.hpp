#pragma once
// Exact k-nearest-neighbour search in a kd-tree (FLANN's single kd-tree index, searched without a
// check limit, so the neighbours are exact), over the rows of a point table. FLANN's headers are
// included only in kd_tree.cpp.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

namespace hf::retrieval {

struct Neighbour {
  std::uint32_t index = 0;
  float distance_sq = 0;  // squared Euclidean distance
};

class KdTree {
 public:
  // `points`: n × D, one point per row (copied).
  explicit KdTree(const Eigen::MatrixXf& points);
  ~KdTree();
  KdTree(KdTree&&) noexcept;
  KdTree& operator=(KdTree&&) noexcept;

  std::size_t size() const;
  int dimension() const;
  // The min(k, size()) nearest rows to `query` (D values), nearest first; ties by lower index.
  std::vector<Neighbour> nearest(const float* query, int k) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hf::retrieval
