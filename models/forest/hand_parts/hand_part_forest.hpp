#pragma once
// The trained per-pixel hand-part classifier: trees of depth-difference tests over one shared
// table of leaf class posteriors (the full posterior, not only its argmax), the settings it was
// trained with, its per-depth training metrics and the part-to-joint regressor. In memory it is
// one node table per tree (tree_table.hpp), which every walk reads, and the sparse leaf table
// (leaf_posterior_table.hpp): about 29 bytes per split node and 4 per leaf plus 5 per distinct
// (class, probability) entry, near the size of the deflated model file.
#include "datasets/camera.hpp"
#include "datasets/core/provenance.hpp"
#include "models/forest/engine/leaf_posterior_table.hpp"
#include "models/forest/engine/tree_table.hpp"
#include "models/forest/engine/tree_trainer.hpp"
#include "models/forest/hand_parts/depth_difference_feature.hpp"
#include "models/forest/hand_parts/lockstep_tree_walk.hpp"
#include "models/forest/hand_parts/part_joint_regressor.hpp"
#include "models/forest/hand_parts/rdf_settings.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

namespace hf::forest {

struct HandPartForest {
  RdfSettings settings;
  std::vector<TreeTable<DepthDifferenceFeature>> trees;
  std::vector<std::int32_t> leaf_offset;  // first leaf of tree t in the shared leaf table
  // P(c | leaf), each row sums to 1: what every walk reads once the forest is prepared.
  LeafPosteriorTable leaves;
  // The same rows dense, [leaves][class_count], as a trainer or a loader appends them;
  // prepare_inference() moves them into `leaves` and empties this.
  std::vector<float> leaf_posterior;
  std::vector<std::vector<LevelMetrics>> levels;  // per tree, per depth
  PartJointRegressor joints = PartJointRegressor::skeleton_prior();
  core::Provenance provenance;
  nlohmann::json training_data = nlohmann::json::object();
  // The camera whose pixel·metres the probe offsets are in (the training set's); unset for a
  // model file of format version 1, whose probes are never rescaled.
  std::optional<datasets::Camera> training_camera;

  int class_count() const { return settings.class_count(); }
  // The probe ratios of a frame of `camera` (probe_ratios.hpp); 1 without a training camera.
  ProbeRatios probe_ratios_for(const datasets::Camera& camera) const {
    return training_camera ? probe_ratios(camera, *training_camera) : ProbeRatios{};
  }
  std::size_t leaf_count() const {
    return leaf_posterior.empty() ? leaves.leaf_count() : leaf_posterior.size() / static_cast<std::size_t>(class_count());
  }
  // The leaf rows dense, [leaves][class_count] (the model file's dataset).
  std::vector<float> dense_leaf_posterior() const { return leaf_posterior.empty() ? leaves.dense() : leaf_posterior; }

  // Makes the forest ready to label: moves the dense leaf rows into the sparse `leaves` and
  // chooses the walk of posteriors(), sixteen pixels in lockstep when the CPU runs it and
  // `lockstep` (false keeps the scalar pool, for tests and the bench's comparison). Both walks
  // and leaf_at read `trees` themselves, there is no traversal copy. The trainer and the loader
  // call it; the walks need it (they read `leaves`), and it may be called again.
  void prepare_inference(bool lockstep = true);
  bool uses_lockstep_walk() const { return lockstep_; }

  // The shared-table leaf that tree t reaches at foreground pixel (x, y) of `image`.
  std::int32_t leaf_at(std::size_t tree, const ProbeImage& image, int x, int y) const {
    // The offset scale of Eq. (1) with the image's probe ratios, once per pixel instead of once
    // per node (the same float expression as depth_difference_mm, so the same leaves).
    const ProbeScale scale = probe_scale(static_cast<float>(image.at(x, y)), image.ratios());
    const SplitNode<DepthDifferenceFeature>* nodes = trees[tree].nodes.data();
    NodeRef n = trees[tree].root;
    while (n >= 0) {
      const SplitNode<DepthDifferenceFeature>& p = nodes[n];
      // A branch, not next(): one walk alone gains from speculating down the predicted child.
      n = depth_difference_at_scale_mm(p.feature, image, x, y, scale) < p.threshold ? p.child[0] : p.child[1];
    }
    return leaf_offset[tree] + leaf_of_ref(n);
  }
  // Eq. (4) of Shotton et al.: P(c | I, x) = 1/T sum_t P_t(c | I, x), written to out[class_count].
  void posterior(const ProbeImage& image, int x, int y, float* out) const;
  // The same posterior for `count` foreground pixels (x_px[i], y_px[i]) of one image, written to
  // out[i * class_count ...]; same values as posterior() pixel by pixel. 256 pixels at a time, each
  // tree is walked by sixteen pixels in lockstep with AVX-512 (lockstep_tree_walk.hpp), otherwise
  // by a pool of sixteen scalar walks in flight at once, so the cache misses of several walks
  // overlap instead of following one another; then the reached leaves' rows are added. No
  // allocation, no OpenMP: one call is one core's work.
  void posteriors(const ProbeImage& image, const std::uint16_t* x_px, const std::uint16_t* y_px, std::size_t count,
                  float* out) const;
  // Eq. (5): the most probable class (lowest label on ties).
  static int argmax(const float* posterior, int class_count);

  // Bytes held by the trees and the leaf tables (what loading the model costs).
  std::size_t memory_bytes() const;
  bool operator==(const HandPartForest& o) const {
    return trees == o.trees && leaf_offset == o.leaf_offset && leaves == o.leaves && leaf_posterior == o.leaf_posterior;
  }

 private:
  bool lockstep_ = false;  // lockstep_walk_available() and prepare_inference(true)
};

}  // namespace hf::forest
