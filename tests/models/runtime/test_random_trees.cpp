// Deep random trees with wide fractional offsets on a sloped random surface: every probe offset
// is rounded from a product, so any change of rounding (a multiply-add contracted into one fused
// operation, a different order) moves some probe by a pixel and some pixel to another leaf.
#include "datasets/core/random_stream.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/runtime/export/hand_part_forest_export.hpp"
#include "models/runtime/handforge_runtime.hpp"

#include <cstring>
#include <gtest/gtest.h>

namespace hf::runtime {

namespace {
// T complete trees of depth `depth`, features uniform in a disc of 60 px·m, leaf rows over three
// random classes.
forest::HandPartForest random_forest(int T, int depth, std::uint64_t seed) {
  core::RandomStream rng(seed);
  forest::HandPartForest f;
  const int C = f.class_count();
  std::int32_t offset = 0;
  for (int t = 0; t < T; ++t) {
    forest::TreeTable<forest::DepthDifferenceFeature> tree;
    const int splits = (1 << depth) - 1;
    for (int i = 0; i < splits; ++i) {
      const forest::DepthDifferenceFeature feature = forest::draw_depth_difference_feature(rng, 60.0, 0.3);
      tree.add_split(feature, static_cast<float>(rng.uniform(-120, 120)));
    }
    tree.root = 0;
    for (int i = 0; i < splits; ++i)
      for (int side = 0; side < 2; ++side) {
        const int child = 2 * i + 1 + side;
        tree.set_child(i, side == 0, child < splits ? child : forest::leaf_ref(child - splits));
      }
    tree.leaf_count = splits + 1;
    f.leaf_offset.push_back(offset);
    offset += tree.leaf_count;
    f.trees.push_back(tree);
  }
  for (std::int32_t l = 0; l < offset; ++l) {
    std::vector<float> row(static_cast<std::size_t>(C), 0.0f);
    float sum = 0;
    for (int k = 0; k < 3; ++k) {
      const float p = static_cast<float>(rng.uniform(0.05, 1.0));
      row[rng.below(static_cast<std::uint64_t>(C))] += p, sum += p;
    }
    for (float& p : row) p /= sum;
    f.leaf_posterior.insert(f.leaf_posterior.end(), row.begin(), row.end());
  }
  f.prepare_inference();
  return f;
}

datasets::Frame random_surface(std::uint64_t seed) {
  core::RandomStream rng(seed);
  datasets::Frame f;
  f.camera = datasets::icvl_camera();
  f.depth = datasets::DepthImage(f.camera.width_px, f.camera.height_px);
  const double a = rng.uniform(-2, 2), b = rng.uniform(-2, 2);
  for (int v = 10; v < 230; ++v)
    for (int u = 20; u < 300; ++u)
      if (rng.uniform() > 0.05)  // sensor holes
        f.depth.set(u, v, static_cast<float>(600 + a * (u - 160) + b * (v - 120) + 40 * std::sin(u * 0.07) + rng.uniform(0, 3)));
  return f;
}
}  // namespace

TEST(RuntimeRandomTrees, BothWalksReachTheToolchainsLeavesOnWideFractionalOffsets) {
  const forest::HandPartForest forest = random_forest(3, 10, 11);
  const std::string bytes = hand_part_forest_runtime_bytes(forest, effective_labelling(forest, {}), forest::MeanShiftSettings{},
                                                           std::nullopt, "{}");
  hfrt::Model runtime = hfrt::Model::from_memory(bytes.data(), bytes.size());
  for (std::uint64_t seed : {1, 2, 3}) {
    const datasets::Frame f = random_surface(seed);
    const forest::FrameLabelling expected = forest::label_frame(forest, f, effective_labelling(forest, {}), 0);
    for (bool vector_walk : {true, false}) {
      SCOPED_TRACE(vector_walk ? "vector walk" : "scalar walk");
      runtime.set_vector_walk(vector_walk);
      const hfrt::Labelling got = runtime.label(f.depth.depth_mm().data(), f.depth.width(), f.depth.height(),
                                                {f.camera.fx_px, f.camera.fy_px, f.camera.cx_px, f.camera.cy_px, false});
      ASSERT_EQ(got.posterior.size(), expected.posterior.size());
      EXPECT_GT(got.pixel.size(), 50000u);
      EXPECT_EQ(std::memcmp(got.posterior.data(), expected.posterior.data(), got.posterior.size() * sizeof(float)), 0);
      EXPECT_EQ(got.forest_label, expected.forest_label);
    }
  }
}

}  // namespace hf::runtime
