#include "models/lrf/lrf_forest.hpp"

#include "datasets/benchmark_layouts.hpp"

namespace hf::lrf {

std::vector<int> stage_vertices(const latent_tree::LatentTreeModel& ltm) {
  std::vector<int> v;
  for (int i = 0; i < ltm.vertex_count(); ++i)
    if (!ltm.vertex(i).is_leaf()) v.push_back(i);
  return v;
}

std::vector<int> vertex_depths(const latent_tree::LatentTreeModel& ltm) {
  // Breadth-first numbering: a parent precedes its children.
  std::vector<int> depth(ltm.vertex_count(), 0);
  for (int i = 1; i < ltm.vertex_count(); ++i) depth[i] = depth[ltm.vertex(i).parent] + 1;
  return depth;
}

std::vector<int> LrfForest::stage_vertices() const { return lrf::stage_vertices(ltm); }

const datasets::JointLayout& LrfForest::layout() const { return datasets::benchmark_joints(joint_layout).layout; }

}  // namespace hf::lrf
