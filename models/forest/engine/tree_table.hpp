#pragma once
// Compact storage of one trained tree: a table of its split nodes only, in breadth-first order,
// with children referenced by tagged indices. Leaves carry no row here: a child reference below
// zero names a leaf of the forest's shared leaf table, so a tree costs sizeof(SplitNode) + 1 bytes
// per split node (29 for the depth-difference feature) and nothing per unused depth (unlike
// Sherwood's full 2^depth arrays).
//
// This one table is what the trainer writes, what the model file stores and what every
// traversal reads: each split node is one record holding everything its test reads (feature,
// threshold, both children), so a scalar walk touches one record per level and the AVX-512
// lockstep walk (lockstep_tree_walk.hpp) gathers the fields of sixteen records with one strided
// index (record * sizeof(SplitNode) / 4 + field), with no traversal copy beside it. The node kind
// is a separate column: no traversal reads it while the binary test is the only kind.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace hf::forest {

// >= 0: index of a split node in the same tree; < 0: leaf -1 - ref of the tree's leaves.
using NodeRef = std::int32_t;
constexpr bool is_leaf(NodeRef r) { return r < 0; }
constexpr std::int32_t leaf_of_ref(NodeRef r) { return -1 - r; }
constexpr NodeRef leaf_ref(std::int32_t leaf) { return -1 - leaf; }

// The kinds of internal node. The binary test is the only kind the RDF uses; later families
// (the Latent Regression Forest's division nodes) add kinds here and their traversal rules.
enum class NodeKind : std::uint8_t { kBinaryTest = 0 };

template <typename Feature>
struct SplitNode {
  Feature feature;
  float threshold = 0;  // samples with response < threshold go left
  // [0] left (response < threshold), [1] right. An array, so that a walk can index
  // child[response >= threshold] instead of branching on a comparison that goes either way half
  // the time (a mispredicted branch per node flushes the other walks in flight).
  NodeRef child[2] = {leaf_ref(0), leaf_ref(0)};

  NodeRef next(float response) const { return child[static_cast<int>(!(response < threshold))]; }
  bool operator==(const SplitNode&) const = default;
};

template <typename Feature>
struct TreeTable {
  NodeRef root = leaf_ref(0);
  std::vector<SplitNode<Feature>> nodes;
  std::vector<std::uint8_t> kind;  // NodeKind per split node
  std::int32_t leaf_count = 0;

  std::size_t split_count() const { return nodes.size(); }

  // Appends a split node whose children are not known yet; returns its index.
  NodeRef add_split(const Feature& f, float t) {
    kind.push_back(static_cast<std::uint8_t>(NodeKind::kBinaryTest));
    nodes.push_back({f, t});
    return static_cast<NodeRef>(nodes.size() - 1);
  }
  // Sets child 0 (left) or 1 (right) of split node `parent`.
  void set_child(NodeRef parent, bool left, NodeRef ref) { nodes[parent].child[left ? 0 : 1] = ref; }

  // The tree-local leaf reached by a sample; `response(feature)` evaluates a feature on it.
  template <typename Response>
  std::int32_t find_leaf(Response&& response) const {
    NodeRef n = root;
    while (n >= 0) {
      const SplitNode<Feature>& s = nodes[n];
      n = response(s.feature) < s.threshold ? s.child[0] : s.child[1];
    }
    return leaf_of_ref(n);
  }

  // Depth of the deepest leaf (0 for a single-leaf tree).
  int depth() const {
    int best = 0;
    std::vector<std::pair<NodeRef, int>> stack = {{root, 0}};
    while (!stack.empty()) {
      auto [n, d] = stack.back();
      stack.pop_back();
      if (n < 0) {
        best = std::max(best, d);
        continue;
      }
      stack.push_back({nodes[n].child[0], d + 1});
      stack.push_back({nodes[n].child[1], d + 1});
    }
    return best;
  }

  // Bytes of the node records and kinds (the capacity: what the tree holds on the heap).
  std::size_t memory_bytes() const { return kind.capacity() + nodes.capacity() * sizeof(SplitNode<Feature>); }
  // Returns the growth slack of the trainer's push_backs to the heap.
  void shrink_to_fit() {
    nodes.shrink_to_fit();
    kind.shrink_to_fit();
  }
  bool operator==(const TreeTable&) const = default;
};

}  // namespace hf::forest
