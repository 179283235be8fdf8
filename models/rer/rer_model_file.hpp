#pragma once
// The RER model file. HDF5, kind "rer", format version 2 (folded tiers) or 1 (PCA and ridge):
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
//   /tiers/<k>             k = 0 … K−1, each, in version 2 (what prediction uses, Tier::fold):
//        w                 float32 63 × D: W = R Pᵀ, the tier's update of the raw features
//        c                 float32 63: c = b − W μ
//        pca_variance      float64 c, and attribute total_variance (the components kept)
//                          and in version 1 (written on request: the PCA basis, ~20× larger):
//        pca_mean          float64 D
//        pca_basis         float32 D × c (column i: the i-th principal direction)
//        pca_variance      float64 c, and attribute total_variance
//        ridge_r           float64 63 × c
//        ridge_b           float64 63
//   /training_camera       the first training pack's camera (datasets/camera_hdf5.hpp). The offsets
//                          are metric and turned into pixels by the frame's own focal length, so a
//                          frame of another camera reads the same physical neighbourhood.
//
// Version history: 1 — first version; 2 — the tiers stored folded (w, c) instead of the PCA mean and
// basis and the ridge map: 63 × D floats per tier instead of D × (c + 1) + 63 × c values (5.3 MB
// instead of 73 MB at f = 500, c ≈ 1,000). W is the same float matrix that folding the version-1
// values gives, so the predictions are the same to the bit. Both versions are read.
#include "models/rer/rer_model.hpp"

#include <filesystem>

namespace hf::rer {

inline constexpr const char* kRerKind = "rer";
inline constexpr int kRerFormatVersion = 2;
inline constexpr int kRerPcaFormatVersion = 1;  // the tiers as PCA and ridge

enum class RerStorage { kFolded, kPcaAndRidge };
inline constexpr const char* kRerMethod = "cdo-rer";  // the predictions' method

// Written atomically, as version 2 (kFolded) or 1 (kPcaAndRidge, which needs the tiers' PCA and
// ridge: a model loaded from a version-2 file has only their folded maps). Throws hf::core::Error
// naming the file for a model whose sizes disagree.
void save_rer_model(const std::filesystem::path& path, const RerModel& model, RerStorage storage = RerStorage::kFolded);
// Throws hf::core::Error naming the file and the field for a wrong header, settings that do not
// parse or are out of range, sizes that disagree, non-finite values, or offsets beyond the radius.
// The tiers of a version-1 file are folded (Tier::fold) from the stored values; those of a version-2
// file hold only w, c and the PCA's variances (pca.basis, pca.mean and the ridge map empty).
RerModel load_rer_model(const std::filesystem::path& path);

}  // namespace hf::rer
