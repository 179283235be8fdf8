#include "models/forest/hand_parts/hand_part_forest.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>

namespace hf::forest {

namespace {
void require_prepared(const HandPartForest& f) {
  if (!f.leaf_posterior.empty())
    throw core::Error("hand-part forest: prepare_inference() was not called after the leaf rows were added");
}
}  // namespace

void HandPartForest::posterior(const ProbeImage& image, int x, int y, float* out) const {
  require_prepared(*this);
  const int C = class_count();
  std::fill(out, out + C, 0.0f);
  for (std::size_t t = 0; t < trees.size(); ++t) leaves.add_to(leaf_at(t, image, x, y), out);
  const float inv = trees.empty() ? 0.0f : 1.0f / static_cast<float>(trees.size());
  for (int c = 0; c < C; ++c) out[c] *= inv;
}

namespace {
// leaf[i] = the leaf reference that pixel (x_px[i], y_px[i]) reaches in `tree`, by a pool of
// scalar walks in flight at once, so that the cache misses of several walks overlap instead of
// following one another; a walk that reaches its leaf records it and hands its slot to the next
// pixel, so the pool stays full however uneven the leaf depths. The same contract as
// lockstep_walk, on any CPU.
void pooled_walk(const TreeTable<DepthDifferenceFeature>& tree, const ProbeImage& image, const std::uint16_t* x_px,
                 const std::uint16_t* y_px, std::size_t count, NodeRef* leaf) {
  const NodeRef root = tree.root;
  if (root < 0) {
    std::fill(leaf, leaf + count, root);
    return;
  }
  const SplitNode<DepthDifferenceFeature>* nodes = tree.nodes.data();
  struct Walk {
    NodeRef node;
    int x, y;
    ProbeScale scale;  // once per pixel, as HandPartForest::leaf_at
    std::size_t pixel;
  };
  constexpr std::size_t kSlots = 16;  // hf-train bench, 1,000 points: 16 walks 0.70x pixel by pixel, 8 walks 0.80x
  Walk pool[kSlots];
  std::size_t active = 0, next = 0;
  auto start = [&](Walk& w) {
    w.pixel = next++;
    w.x = x_px[w.pixel], w.y = y_px[w.pixel];
    w.scale = probe_scale(static_cast<float>(image.at(w.x, w.y)), image.ratios());
    w.node = root;
  };
  while (active < kSlots && next < count) start(pool[active++]);
  while (active > 0) {
    for (std::size_t s = 0; s < active;) {
      Walk& w = pool[s];
      const SplitNode<DepthDifferenceFeature>& p = nodes[w.node];
      w.node = p.next(depth_difference_at_scale_mm(p.feature, image, w.x, w.y, w.scale));
      if (w.node >= 0) {
        ++s;
        continue;
      }
      leaf[w.pixel] = w.node;
      if (next < count) {
        start(w);
        ++s;
      } else {
        w = pool[--active];  // the last walk takes this slot and steps next
      }
    }
  }
}
}  // namespace

void HandPartForest::posteriors(const ProbeImage& image, const std::uint16_t* x_px, const std::uint16_t* y_px,
                                std::size_t count, float* out) const {
  require_prepared(*this);
  const std::size_t C = static_cast<std::size_t>(class_count());
  const std::size_t T = trees.size();
  if (T == 0) {
    std::fill(out, out + count * C, 0.0f);
    return;
  }
  const float inv = 1.0f / static_cast<float>(T);
  // Each tree walks a batch of pixels first and the leaf rows are added afterwards: the sparse
  // rows' varying lengths then cost their mispredicted loop exits outside the walks (inside, each
  // would flush the other walks in flight).
  constexpr std::size_t kBatch = 256;  // pixels whose rows stay in L1 while every tree adds to them
  NodeRef reached[kBatch];
  for (std::size_t b0 = 0; b0 < count; b0 += kBatch) {
    const std::size_t n = std::min(kBatch, count - b0);
    for (std::size_t t = 0; t < T; ++t) {
      if (lockstep_)
        lockstep_walk(trees[t], image, x_px + b0, y_px + b0, n, reached);
      else
        pooled_walk(trees[t], image, x_px + b0, y_px + b0, n, reached);
      // Eq. (4) in posterior()'s order: 0, + P_1, + P_2, ..., then * 1/T.
      for (std::size_t i = 0; i < n; ++i) {
        float* o = out + (b0 + i) * C;
        if (t == 0) std::fill(o, o + C, 0.0f);
        leaves.add_to(leaf_offset[t] + leaf_of_ref(reached[i]), o);
        if (t + 1 == T)
          for (std::size_t c = 0; c < C; ++c) o[c] *= inv;
      }
    }
  }
}

int HandPartForest::argmax(const float* p, int class_count) {
  return static_cast<int>(std::max_element(p, p + class_count) - p);
}

void HandPartForest::prepare_inference(bool lockstep) {
  for (auto& t : trees) t.shrink_to_fit();
  leaf_offset.shrink_to_fit();
  if (!leaf_posterior.empty()) {
    leaves = LeafPosteriorTable(leaf_posterior, class_count());
    std::vector<float>().swap(leaf_posterior);  // release the dense rows, not only clear them
  }
  lockstep_ = lockstep && lockstep_walk_available() && !trees.empty() &&
              std::all_of(trees.begin(), trees.end(), [](const auto& t) { return lockstep_walk_fits(t); });
}

std::size_t HandPartForest::memory_bytes() const {
  std::size_t b = leaves.memory_bytes() + leaf_posterior.capacity() * sizeof(float) +
                  leaf_offset.capacity() * sizeof(std::int32_t);
  for (const auto& t : trees) b += t.memory_bytes();
  return b;
}

}  // namespace hf::forest
