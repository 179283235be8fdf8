#pragma once
// The retrieval database as a model file (kind "retrieval-db", format version 1). HDF5 layout beside
// the shared header (models/model_file.hpp):
//   attributes  tiny_image (JSON: box_mm, edge_step_mm, min_hand_px), segmentation (JSON: the query's
//               hand region settings), joint_layout ("canonical"), joint_count
//   poses [N, 26] float, joints_mm [N, 3J] float, edges [N, 512] uint8 (bit-packed 64 × 64)
//   small_entries [S] uint32, small_tiny [S, 4096] uint8
//   image_pca/{mean [4096], axes [D, 4096], variance [D]}, pose_pca/{mean [3J], axes [P, 3J], variance [P]}
//   training_camera  the render camera (datasets::h5::write_camera; the group every family names so)
// Large tables are chunked and deflated. The reader checks every value (RetrievalDatabase::check).
#include "models/retrieval/retrieval_database.hpp"

#include <filesystem>

namespace hf::retrieval {

void save_retrieval_database(const std::filesystem::path& path, const RetrievalDatabase& db);
RetrievalDatabase load_retrieval_database(const std::filesystem::path& path);

nlohmann::json tiny_settings_json(const TinyImageSettings& s);
nlohmann::json segmentation_json(const segmentation::HandRegionSettings& s);

}  // namespace hf::retrieval
