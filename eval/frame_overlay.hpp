#pragma once
// One frame drawn for a person: its depth in grey (near = bright), the ground-truth skeleton in
// green and the prediction in red along the joint set's parent links, the joint with the largest
// error ringed and named, and a legend line. Cropped around both skeletons and enlarged.
#include "datasets/camera.hpp"
#include "datasets/depth_image.hpp"
#include "datasets/joint_layout.hpp"
#include "datasets/pose_set.hpp"

#include <optional>
#include <string>

namespace hf::eval {

struct FrameOverlay {
  const datasets::Camera* camera = nullptr;
  const datasets::JointLayout* layout = nullptr;
  const datasets::PoseSet* ground_truth = nullptr;  // frame `gt_frame` of it
  std::size_t gt_frame = 0;
  const datasets::PoseSet* prediction = nullptr;    // frame `pred_frame` of it, the same joint set
  std::size_t pred_frame = 0;
  const datasets::DepthImage* depth = nullptr;      // null: no depth (label files)
  int worst_joint = -1;
  std::string caption;                              // the legend's first line
  int size_px = 360;                                // the square output's side
};

// PNG bytes. Throws hf::core::Error when the image cannot be encoded.
std::string encode_frame_overlay_png(const FrameOverlay& o);

}  // namespace hf::eval
