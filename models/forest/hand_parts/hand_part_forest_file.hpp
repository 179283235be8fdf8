#pragma once
// The model file of the per-pixel hand-part forest. HDF5, kind "hand-part-rdf", format version 1:
//
//   /                     the shared model header (models/model_file.hpp: magic, kind,
//                         format_version, provenance, training_data) and
//                         parameters      JSON text of RdfSettings (the full training configuration)
//                         feature         "depth_difference" (probe offsets in pixel·metres)
//                         class_names     JSON list; class index c is hand-part label c
//                         training_metrics JSON list, one entry per tree and depth: nodes, splits,
//                                         leaves, samples, mean_entropy_bits, mean_gain_bits
//                         tree_count
//   /trees/<t>            one group per tree (t = 0, 1, ...), attributes root (node reference),
//                         leaf_offset, leaf_count; datasets over its S split nodes, breadth-first:
//                           kind u8[S], left i32[S], right i32[S] (>= 0 split node, < 0 leaf -1-ref),
//                           threshold_mm f32[S], offsets_px_m f32[S, 4] (u_dx, u_dy, v_dx, v_dy)
//   /leaf_posterior       f32 [L, C], shared by all trees; tree t owns rows leaf_offset .. +leaf_count
//   /joint_regressor      part_a i32[21], part_b i32[21], t f64[21], zeta_mm f64[21]; attribute
//                         fitted_frames (models/forest/hand_parts/part_joint_regressor.hpp)
//
// Version history: 1 — first version.
// Loading reads each table once into the forest's own tables: one record per split node, which
// every walk reads, and the dense leaf rows turned into the sparse leaf table; memory after
// loading is about the model's size (HandPartForest::memory_bytes).
#include "models/forest/hand_parts/hand_part_forest.hpp"

#include <filesystem>

namespace hf::forest {

inline constexpr const char* kHandPartForestKind = "hand-part-rdf";
inline constexpr int kHandPartForestFormatVersion = 1;

// Written atomically (temporary name, then rename). Same forest and provenance: same bytes.
void save_hand_part_forest(const std::filesystem::path& path, const HandPartForest& forest);

// Throws hf::core::Error naming the file and the field for a wrong magic, kind or version, a missing
// object, or tables that do not fit together (child or leaf references out of range).
HandPartForest load_hand_part_forest(const std::filesystem::path& path);

nlohmann::json training_metrics_json(const HandPartForest& forest);

}  // namespace hf::forest
