#pragma once
// The model file of the Latent Regression Forest. HDF5, kind "lrf", format version 1:
//
//   /                     the shared model header (models/model_file.hpp: magic, kind, format_version,
//                         provenance, training_data) and
//                         parameters       JSON text of LrfSettings (the full training configuration)
//                         feature          "centred_depth_difference" (Eq. 5; probe offsets in
//                                          pixel·metres of the training camera, normalised by I(ρ0))
//                         joint_layout     the LTM's joint set (datasets/benchmark_layouts.hpp)
//                         joint_count      J
//                         subsets          D of Algorithm 1, as trained
//                         tree_count       T
//                         ltm_distance     the distance the embedded LTM was learnt from
//                         ltm_fingerprint  FNV-1a (hex) of the bytes of the LTM file it was trained with
//   /ltm                  the latent tree model, embedded: kind u8[V] (0 latent, 1 joint, 2 centroid),
//                         joint i32[V], left i32[V], right i32[V] (-1 for a leaf), breadth-first as in
//                         the latent-tree file (models/latent_tree/latent_tree_file.hpp); the reader
//                         rebuilds it and refuses a table that is not its canonical numbering
//   /trees/<t>/<s>        stage s of tree t (s over the LTM's non-leaf vertices, ascending): attributes
//                         vertex, root, leaf_count (division nodes), error_split_nodes; datasets over its
//                         S split nodes: kind u8[S], left i32[S], right i32[S] (>= 0 split node, < 0
//                         division node -1-ref), threshold_mm f32[S], offsets_px_m f32[S, 4];
//                         division_mm f32[leaf_count, 6]: per division node the offsets of the vertex's
//                         two children from its position (child 0 then child 1, xyz, mm)
//   /training_camera      the camera of the probe offsets (datasets/camera_hdf5.hpp attributes); a frame of
//                         another camera scales every probe by f_frame / f_train per axis
//
// Version history: 1 — first version.
#include "models/lrf/lrf_forest.hpp"

#include <filesystem>

namespace hf::lrf {

inline constexpr int kLrfFormatVersion = 1;

// Written atomically; the same forest and provenance give the same bytes.
void save_lrf(const std::filesystem::path& path, const LrfForest& forest);

// Throws hf::core::Error naming the file and the field for a wrong magic, kind or version, a missing
// object, an LTM table that is not a valid canonical tree, stages that do not match its vertices,
// child references out of range or not forward, division tables of another size, a non-finite or
// implausible value (offsets beyond 5 m) or a training camera check_training_camera refuses.
LrfForest load_lrf(const std::filesystem::path& path);

}  // namespace hf::lrf
