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

void HandPartForest::posteriors(const ProbeImage& image, const std::uint16_t* x_px, const std::uint16_t* y_px,
                                std::size_t count, float* out) const {
  const int C = class_count();
  std::fill(out, out + count * C, 0.0f);
  constexpr std::size_t kLanes = 8;
  for (std::size_t t = 0; t < trees.size(); ++t) {
    for (std::size_t g = 0; g < count; g += kLanes) {
      const std::size_t lanes = std::min(kLanes, count - g);
      NodeRef n[kLanes];
      float d[kLanes];
      int x[kLanes], y[kLanes];
      for (std::size_t l = 0; l < lanes; ++l) {
        x[l] = x_px[g + l], y[l] = y_px[g + l];
        d[l] = image.at(x[l], y[l]);
        n[l] = trees[t].root;
      }
      if (packed_.size() == trees.size()) {
        const PackedSplit* nodes = packed_[t].data();
        for (bool active = true; active;) {
          active = false;
          for (std::size_t l = 0; l < lanes; ++l) {
            if (n[l] < 0) continue;
            const PackedSplit& p = nodes[n[l]];
            n[l] = depth_difference_mm(p.feature, image, x[l], y[l], d[l]) < p.threshold_mm ? p.left : p.right;
            active |= n[l] >= 0;
          }
        }
      }
      for (std::size_t l = 0; l < lanes; ++l) {
        const std::int32_t leaf = packed_.size() == trees.size() ? leaf_offset[t] + leaf_of_ref(n[l])
                                                                 : leaf_at(t, image, x[l], y[l]);
        const float* row = leaf_posterior.data() + static_cast<std::size_t>(leaf) * C;
        float* o = out + (g + l) * C;
        for (int c = 0; c < C; ++c) o[c] += row[c];
      }
    }
  }
  const float inv = trees.empty() ? 0.0f : 1.0f / static_cast<float>(trees.size());
  for (std::size_t i = 0; i < count * C; ++i) out[i] *= inv;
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
