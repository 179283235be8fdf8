#pragma once
// The HSO model file. HDF5, kind "hso", format version 1:
//
//   /                          the shared model header (models/model_file.hpp: magic, kind,
//                              format_version, provenance, training_data) and
//                              parameters     JSON text of HsoSettings (training and search defaults)
//                              feature        "centred_depth_difference" (Eq. 5; offsets in pixel·metres
//                                             of the training camera, normalised by p_l's depth)
//                              rig            "webxr-generic-hand-right" (the rig whose 26-DoF pose the
//                                             leaves' θ are angles of; hand/hand_rig.hpp)
//                              partial_pose_count  12
//   /partial_poses/<p>         attributes zeta_dims, theta_dims, tree_count (the table of
//                              partial_poses.hpp fixes the dimensions; a file that disagrees is refused)
//     trees/<t>                attributes root, leaf_offset, leaf_count; split nodes breadth-first:
//                              kind u8[S], left i32[S], right i32[S] (>= 0 split node, < 0 leaf -1-ref),
//                              threshold_mm f32[S], offsets_px_m f32[S, 4]
//     leaf_first_cluster       i32 [L + 1], rising from 0 to C: leaf l's clusters
//     cluster_weight           f32 [C] in (0, 1], summing to 1 per leaf
//     cluster_zeta_mm          f32 [C, zeta_dims] mean child offsets (|value| <= 5 m)
//     cluster_theta_mean       f32 [C, theta_dims] θ mean (angles in rad, quaternion (w, x, y, z), scale)
//     cluster_theta_std        f32 [C, theta_dims] θ standard deviation, >= 0
//   /training_camera           the camera of the offsets (datasets/camera_hdf5.hpp); a frame of
//                              another camera scales every probe by f_frame / f_train per axis
//
// Version history: 1 — first version.
#include "models/hso/hso_model.hpp"

#include <filesystem>

namespace hf::hso {

inline constexpr const char* kHsoModelKind = "hso";
inline constexpr int kHsoFormatVersion = 1;
inline constexpr const char* kHsoRig = "webxr-generic-hand-right";

// Written atomically; the same model and provenance give the same bytes.
void save_hso_model(const std::filesystem::path& path, const HsoModel& model);
// Throws hf::core::Error naming the file and the field for a wrong magic or kind, an unknown
// version, a missing object, tables that do not fit together (dimensions other than the partial
// pose's, child, leaf or cluster references out of range), non-finite or implausible values, or a
// training camera check_training_camera refuses.
HsoModel load_hso_model(const std::filesystem::path& path);

}  // namespace hf::hso
