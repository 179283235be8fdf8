#pragma once
// The RER model file. HDF5, kind "rer", format version 1:
//
//   /                      the shared model header (models/model_file.hpp: magic, kind,
//                          format_version, provenance, training_data) and
//                          settings              JSON text of RerSettings (rer_settings.hpp): the
//                                                features, the cascade and the perturbation distribution
//                          depth_range_mm        D of Eq. 7 (the tracker's θ_h), in (0, 2000]
//                          tracker_model         path of the CDO tracker file it was trained with
//                          tracker_fnv1a         that file's content fingerprint (file_fingerprint.hpp)
//                          forest_fnv1a          the fingerprint of the forest the tracker names
//                          training_report       JSON text: samples, per-tier components and residuals
//   /offsets_mm            float32 (21 f) × 2: the metric feature offsets, joint-major
//   /tiers/<k>             k = 0 … K−1, each
//        pca_mean          float64 D
//        pca_basis         float32 D × c (column i: the i-th principal direction)
//        pca_variance      float64 c, and attribute total_variance
//        ridge_r           float64 63 × c
//        ridge_b           float64 63
//   /training_camera       the first training pack's camera (datasets/camera_hdf5.hpp). The offsets
//                          are metric and turned into pixels by the frame's own focal length, so a
//                          frame of another camera reads the same physical neighbourhood.
//
// Version history: 1 — first version.
#include "models/rer/rer_model.hpp"

#include <filesystem>

namespace hf::rer {

inline constexpr const char* kRerKind = "rer";
inline constexpr int kRerFormatVersion = 1;
inline constexpr const char* kRerMethod = "cdo-rer";  // the predictions' method

// Written atomically. Throws hf::core::Error naming the file for a model whose sizes disagree.
void save_rer_model(const std::filesystem::path& path, const RerModel& model);
// Throws hf::core::Error naming the file and the field for a wrong header, settings that do not
// parse or are out of range, sizes that disagree, non-finite values, or offsets beyond the radius.
// The tiers are folded (Tier::fold) from the stored values.
RerModel load_rer_model(const std::filesystem::path& path);

}  // namespace hf::rer
