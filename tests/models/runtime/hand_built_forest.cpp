#include "hand_built_forest.hpp"

#include "models/runtime/export/hand_part_forest_export.hpp"

namespace hf::runtime::testing {

forest::HandPartForest hand_built_forest() {
  forest::HandPartForest f;
  const int C = f.class_count();
  for (int t = 0; t < 2; ++t) {
    forest::TreeTable<forest::DepthDifferenceFeature> tree;
    // Root: the probe 5 px·m to the right against the pixel (unary); then one more split left.
    const forest::NodeRef root = tree.add_split({5.0f, 0.0f, 0.0f, 0.0f}, 50.0f);
    const forest::NodeRef left = tree.add_split({0.0f, -4.0f, 3.0f, 0.0f}, -10.0f + t);
    tree.root = root;
    tree.set_child(root, true, left);
    tree.set_child(root, false, forest::leaf_ref(2));
    tree.set_child(left, true, forest::leaf_ref(0));
    tree.set_child(left, false, forest::leaf_ref(1));
    tree.leaf_count = 3;
    f.leaf_offset.push_back(3 * t);
    f.trees.push_back(tree);
  }
  // Rows: pure palm, a 0.75 / 0.25 mix, pure forearm, repeated for the second tree (shared spans).
  for (int t = 0; t < 2; ++t)
    for (int l = 0; l < 3; ++l)
      for (int c = 0; c < C; ++c)
        f.leaf_posterior.push_back(l == 0 ? (c == 0 ? 1.0f : 0.0f) : l == 1 ? (c == 4 ? 0.75f : c == 5 ? 0.25f : 0.0f) : (c == 16 ? 1.0f : 0.0f));
  f.prepare_inference(false);
  return f;
}

std::string hand_built_runtime_bytes() {
  const forest::HandPartForest f = hand_built_forest();
  return hand_part_forest_runtime_bytes(f, effective_labelling(f, {}), forest::MeanShiftSettings{}, std::nullopt, "{\"test\":true}");
}

}  // namespace hf::runtime::testing
