#pragma once
// handforge's HDF5 predictions: what hf-predict writes and hf-eval reads (schema in
// eval/predictions_format.md, format "handforge-predictions", version 1).
//
//   /                 attributes: format, format_version, joint_layout (benchmark joint-set name),
//                     camera_name, camera_fx_px, camera_fy_px, camera_cx_px, camera_cy_px,
//                     camera_width_px, camera_height_px, camera_y_up, frame_count, method, and the
//                     provenance (tool, version, git_revision, seed, config as JSON text)
//   /joints_xyz_mm    float32 [N, J, 3], camera frame in the camera's convention (y-down unless y_up)
//   /joints_valid     uint8 [N, J]; 0 = no prediction for this joint (a failure when evaluated)
//   /frame_id         uint8 [bytes]: the N frame ids joined by '\n' (ids of the ground truth's frames)
//   /sequence         uint8 [bytes]: the N sequence names joined by '\n'
#include "datasets/camera.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/pose_set.hpp"

#include <filesystem>
#include <string>

namespace hf::eval {

inline constexpr const char* kPredictionsFormat = "handforge-predictions";
// Version 2: frame_id, sequence and joint_names are HDF5 string arrays (version 1 joined the names
// by newlines in uint8 datasets and had no joint_names; it is still read).
inline constexpr int kPredictionsFormatVersion = 2;

struct PredictionFile {
  std::string method;  // name of the model or method that made the predictions
  datasets::Camera camera;
  datasets::PoseSet poses;  // poses.joint_set is the file's joint_layout
  core::Provenance provenance;
};

// Atomic (temporary name, then rename). Throws hf::core::Error for an unknown joint set or a joint count
// that does not match it.
void write_predictions(const std::filesystem::path& path, const PredictionFile& predictions);
// Throws hf::core::Error naming the file and the attribute or dataset at fault.
PredictionFile read_predictions(const std::filesystem::path& path);

}  // namespace hf::eval
