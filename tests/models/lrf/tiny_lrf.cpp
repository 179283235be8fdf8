#include "tiny_lrf.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "models/latent_tree/random_latent_tree.hpp"

namespace hf::lrf::testing {

latent_tree::LatentTreeModel three_joint_ltm() {
  latent_tree::RootedTreeSketch s;
  const int j0 = s.add(0), j1 = s.add(1), j2 = s.add(2);
  const int latent = s.add(latent_tree::kLatentLabel, {j1, j2});
  s.root = s.add(latent_tree::kCentroidLabel, {j0, latent});
  return latent_tree::make_latent_tree(s, 3, "three-joint LTM");
}

LrfForest constant_lrf(int trees, const std::array<float, 6>& root_offsets, const std::array<float, 6>& latent_offsets, float tree_shift_mm) {
  LrfForest f;
  f.settings.segmentation = "all-valid";
  f.settings.trees = trees;
  f.ltm = three_joint_ltm();
  f.joint_layout = "icvl";  // any known layout: only the joint count is read by prediction
  f.joint_count = 3;
  f.subsets = 2;
  f.training_camera = datasets::icvl_camera();
  for (int t = 0; t < trees; ++t) {
    LrfTree tree;
    for (int v : f.stage_vertices()) {
      LrfStage st;
      st.vertex = v;
      st.table.root = forest::leaf_ref(0);
      st.table.leaf_count = 1;
      const auto& o = v == 0 ? root_offsets : latent_offsets;
      for (float x : o) st.division_mm.push_back(x + tree_shift_mm * static_cast<float>(t));
      tree.stages.push_back(std::move(st));
    }
    f.trees.push_back(std::move(tree));
  }
  return f;
}

LrfForest constant_icvl_lrf(int trees) {
  LrfForest f;
  f.ltm = latent_tree::random_latent_tree(16, 1);
  f.joint_layout = "icvl";
  f.joint_count = 16;
  f.subsets = 3;
  f.training_camera = datasets::icvl_camera();
  const std::vector<int> stages = f.stage_vertices();
  for (int t = 0; t < trees; ++t) {
    LrfTree tree;
    for (std::size_t s = 0; s < stages.size(); ++s) {
      LrfStage st;
      st.vertex = stages[s];
      st.table.root = forest::leaf_ref(0);
      st.table.leaf_count = 1;
      for (int k = 0; k < 6; ++k) st.division_mm.push_back(static_cast<float>((t + 1 + k) * (s + 1)));
      tree.stages.push_back(std::move(st));
    }
    f.trees.push_back(std::move(tree));
  }
  return f;
}

datasets::Frame flat_frame(double depth_mm) {
  datasets::Frame f;
  f.camera = datasets::icvl_camera();
  f.depth = datasets::DepthImage(f.camera.width_px, f.camera.height_px);
  const int cx = static_cast<int>(f.camera.cx_px), cy = static_cast<int>(f.camera.cy_px);
  for (int y = cy - 10; y <= cy + 10; ++y)
    for (int x = cx - 10; x <= cx + 10; ++x) f.depth.set(x, y, static_cast<float>(depth_mm));
  return f;
}

}  // namespace hf::lrf::testing
