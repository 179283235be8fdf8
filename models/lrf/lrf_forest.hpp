#pragma once
// The Latent Regression Forest (Tang et al. CVPR 2014, §4.2) as trained and as stored. One stage per
// non-leaf vertex i of the latent tree model (the centroid and the latent vertices, J - 1 of them):
// its split nodes test Eq. 5 features centred at the estimate of ρ_i; its leaves are **division
// nodes**, each holding the 6-D offsets (ρ_c0 − ρ_i, ρ_c1 − ρ_i) of vertex i's two children; a sample
// reaching one goes down both paths, into the stage of each latent child, or — for a joint child —
// into a **leaf node** that votes for that joint. The error regressor's layers (Algorithm 1) are split
// nodes grafted below a division node, whose new division nodes hold the corrected offsets.
//
// A stage is one engine TreeTable (split nodes breadth-first with tagged child references), its
// division nodes being the table's leaves; every division node of stage i continues into the one
// stage of each latent child (the paper grows a separate sub-tree below every division node; sharing
// it keeps each stage's training set whole, README.md says why).
#include "datasets/camera.hpp"
#include "datasets/core/provenance.hpp"
#include "models/forest/engine/tree_table.hpp"
#include "models/forest/hand_parts/depth_difference_feature.hpp"
#include "models/forest/hand_parts/probe_ratios.hpp"
#include "models/latent_tree/latent_tree_model.hpp"
#include "models/lrf/lrf_settings.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::datasets {
struct JointLayout;
}

namespace hf::lrf {

inline constexpr std::size_t kDivisionDimensions = 6;  // two children × xyz (Eq. 6)

struct LrfStage {
  int vertex = 0;  // the LTM vertex whose children it divides
  forest::TreeTable<forest::DepthDifferenceFeature> table;
  std::vector<float> division_mm;  // [table.leaf_count, 6]: child 0's then child 1's offset from ρ_i
  std::int32_t error_split_nodes = 0;  // split nodes the error regressor grafted (the last ones of the table)
  const float* division(std::int32_t leaf) const { return division_mm.data() + static_cast<std::size_t>(leaf) * kDivisionDimensions; }
  bool operator==(const LrfStage&) const = default;
};

struct LrfTree {
  std::vector<LrfStage> stages;  // in the order of LrfForest::stage_vertex
  bool operator==(const LrfTree&) const = default;
};

struct LrfForest {
  LrfSettings settings;
  latent_tree::LatentTreeModel ltm;
  std::string ltm_distance;     // the LTM's distance ("geodesic", …)
  std::string ltm_fingerprint;  // FNV-1a of the LTM file's bytes (the LTM by content)
  std::string joint_layout;     // the LTM's joint set (datasets/benchmark_layouts.hpp)
  int joint_count = 0;
  int subsets = 0;              // D of Algorithm 1, as used
  datasets::Camera training_camera;
  std::vector<LrfTree> trees;
  core::Provenance provenance;
  nlohmann::json training_data = nlohmann::json::object();

  // The stages' vertices: the LTM's non-leaf vertices in vertex order (breadth-first from the root).
  std::vector<int> stage_vertices() const;
  forest::ProbeRatios probe_ratios_for(const datasets::Camera& frame) const { return forest::probe_ratios(frame, training_camera); }
  const datasets::JointLayout& layout() const;
};

// The stage vertices of `ltm` (its non-leaf vertices, ascending) and the depth of each vertex.
std::vector<int> stage_vertices(const latent_tree::LatentTreeModel& ltm);
std::vector<int> vertex_depths(const latent_tree::LatentTreeModel& ltm);

}  // namespace hf::lrf
