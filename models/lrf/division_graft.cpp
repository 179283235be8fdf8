#include "models/lrf/division_graft.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>

namespace hf::lrf {

void graft_divisions(LrfStage& stage, const std::vector<DivisionGraft>& grafts) {
  using forest::NodeRef;
  auto& base = stage.table;
  const std::int32_t L = base.leaf_count;
  std::vector<int> graft_of(static_cast<std::size_t>(L), -1);
  for (std::size_t g = 0; g < grafts.size(); ++g) {
    const DivisionGraft& d = grafts[g];
    if (d.division < 0 || d.division >= L || graft_of[d.division] >= 0 || (g > 0 && d.division <= grafts[g - 1].division))
      throw core::Error(fmt::format("error regressor: graft {} names division node {} of a stage of {}", g, d.division, L));
    if (d.layers.leaf_count < 1 || d.division_mm.size() != static_cast<std::size_t>(d.layers.leaf_count) * kDivisionDimensions)
      throw core::Error(fmt::format("error regressor: graft {} holds {} offsets for {} division nodes", g, d.division_mm.size(),
                                    d.layers.leaf_count));
    graft_of[d.division] = static_cast<int>(g);
  }
  // New division numbers, in the order of the old ones; what each old leaf reference becomes.
  std::vector<float> division;
  std::vector<NodeRef> replaced(static_cast<std::size_t>(L));
  std::vector<std::int32_t> first_new_leaf(grafts.size());
  std::int32_t next_leaf = 0;
  const auto first_graft_node = static_cast<NodeRef>(base.nodes.size());
  NodeRef next_node = first_graft_node;
  for (std::int32_t l = 0; l < L; ++l) {
    const int g = graft_of[l];
    if (g < 0) {
      replaced[l] = forest::leaf_ref(next_leaf++);
      division.insert(division.end(), stage.division(l), stage.division(l) + kDivisionDimensions);
      continue;
    }
    const DivisionGraft& d = grafts[g];
    first_new_leaf[g] = next_leaf;
    replaced[l] = forest::is_leaf(d.layers.root) ? forest::leaf_ref(next_leaf + forest::leaf_of_ref(d.layers.root)) : next_node + d.layers.root;
    next_leaf += d.layers.leaf_count;
    next_node += static_cast<NodeRef>(d.layers.split_count());
    division.insert(division.end(), d.division_mm.begin(), d.division_mm.end());
  }
  auto remap_base = [&](NodeRef r) { return forest::is_leaf(r) ? replaced[forest::leaf_of_ref(r)] : r; };
  for (auto& n : base.nodes) n.child[0] = remap_base(n.child[0]), n.child[1] = remap_base(n.child[1]);
  base.root = remap_base(base.root);
  // Append the layers in the order of their division nodes, with their references shifted.
  NodeRef offset = first_graft_node;
  for (std::int32_t l = 0; l < L; ++l) {
    const int g = graft_of[l];
    if (g < 0) continue;
    const DivisionGraft& d = grafts[g];
    auto shift = [&](NodeRef r) { return forest::is_leaf(r) ? forest::leaf_ref(first_new_leaf[g] + forest::leaf_of_ref(r)) : offset + r; };
    for (std::size_t i = 0; i < d.layers.split_count(); ++i) {
      auto n = d.layers.nodes[i];
      n.child[0] = shift(n.child[0]), n.child[1] = shift(n.child[1]);
      base.nodes.push_back(n);
      base.kind.push_back(d.layers.kind[i]);
    }
    offset += static_cast<NodeRef>(d.layers.split_count());
  }
  stage.error_split_nodes += static_cast<std::int32_t>(base.nodes.size()) - first_graft_node;
  base.leaf_count = next_leaf;
  stage.division_mm = std::move(division);
}

}  // namespace hf::lrf
