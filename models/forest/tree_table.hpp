#pragma once
// Compact storage of one trained tree: a structure-of-arrays table of its split nodes only, in
// breadth-first order, with children referenced by tagged indices. Leaves carry no row here: a
// child reference below zero names a leaf of the forest's shared leaf table (leaf_table.hpp), so a
// tree costs ~(17 + sizeof(Feature)) bytes per split node and nothing per unused depth (unlike
// Sherwood's full 2^depth arrays).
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
struct TreeTable {
  NodeRef root = leaf_ref(0);
  std::vector<std::uint8_t> kind;  // NodeKind per split node
  std::vector<NodeRef> left, right;
  std::vector<float> threshold;    // samples with response < threshold go left
  std::vector<Feature> feature;
  std::int32_t leaf_count = 0;

  std::size_t split_count() const { return threshold.size(); }

  // Appends a split node whose children are not known yet; returns its index.
  NodeRef add_split(const Feature& f, float t) {
    kind.push_back(static_cast<std::uint8_t>(NodeKind::kBinaryTest));
    left.push_back(leaf_ref(0));
    right.push_back(leaf_ref(0));
    threshold.push_back(t);
    feature.push_back(f);
    return static_cast<NodeRef>(threshold.size() - 1);
  }

  // The tree-local leaf reached by a sample; `response(feature)` evaluates a feature on it.
  template <typename Response>
  std::int32_t find_leaf(Response&& response) const {
    NodeRef n = root;
    while (n >= 0) n = response(feature[n]) < threshold[n] ? left[n] : right[n];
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
      stack.push_back({left[n], d + 1});
      stack.push_back({right[n], d + 1});
    }
    return best;
  }

  std::size_t memory_bytes() const {
    return kind.size() + (left.size() + right.size()) * sizeof(NodeRef) + threshold.size() * sizeof(float) +
           feature.size() * sizeof(Feature);
  }
  bool operator==(const TreeTable&) const = default;
};

}  // namespace hf::forest
