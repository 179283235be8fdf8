#include "models/forest/hand_part_forest.hpp"

#include <algorithm>

namespace hf::forest {

void HandPartForest::posterior(const ProbeImage& image, int x, int y, float* out) const {
  const int C = class_count();
  std::fill(out, out + C, 0.0f);
  for (std::size_t t = 0; t < trees.size(); ++t) {
    const float* row = leaf_posterior.data() + static_cast<std::size_t>(leaf_at(t, image, x, y)) * C;
    for (int c = 0; c < C; ++c) out[c] += row[c];
  }
  const float inv = trees.empty() ? 0.0f : 1.0f / static_cast<float>(trees.size());
  for (int c = 0; c < C; ++c) out[c] *= inv;
}

int HandPartForest::argmax(const float* p, int class_count) {
  return static_cast<int>(std::max_element(p, p + class_count) - p);
}

void HandPartForest::prepare_inference() {
  packed_.assign(trees.size(), {});
  for (std::size_t t = 0; t < trees.size(); ++t) {
    const auto& tree = trees[t];
    auto& p = packed_[t];
    p.resize(tree.split_count());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = {tree.feature[i], tree.threshold[i], tree.left[i], tree.right[i]};
  }
}

std::size_t HandPartForest::memory_bytes() const {
  std::size_t b = leaf_posterior.size() * sizeof(float) + leaf_offset.size() * sizeof(std::int32_t);
  for (const auto& t : trees) b += t.memory_bytes();
  for (const auto& p : packed_) b += p.size() * sizeof(PackedSplit);
  return b;
}

}  // namespace hf::forest
