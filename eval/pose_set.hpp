#pragma once
// N frames of J joints in xyz millimetres (camera frame) with a validity flag per joint: the one
// shape that ground truth and every method's predictions take inside the evaluator, whatever file
// or loader they came from.
#include "datasets/camera.hpp"
#include "datasets/joint_layout.hpp"
#include "eval/community_format.hpp"
#include "eval/frame_range.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace hf::eval {

struct PoseSet {
  std::string joint_set;                // benchmark joint-set name (datasets/benchmark_layouts.hpp)
  int joint_count = 0;
  std::vector<double> xyz_mm;           // [frame][joint][x, y, z]
  std::vector<std::uint8_t> valid;      // [frame][joint]; 0 = no annotation / no prediction
  std::vector<std::string> frame_ids;   // one per frame (may be empty strings)
  std::vector<std::string> sequences;   // one per frame (may be empty strings)
  // The fingertip slots hold detections without finger identity (e.g. the AR-glasses estimator):
  // fingertip accuracy then matches them one-to-one to the visible tips (Hungarian), not by index.
  bool fingertips_unordered = false;

  std::size_t size() const { return frame_ids.size(); }
  Eigen::Map<const Eigen::Vector3d> joint(std::size_t f, int j) const {
    return Eigen::Map<const Eigen::Vector3d>(xyz_mm.data() + (f * joint_count + j) * 3);
  }
  bool is_valid(std::size_t f, int j) const { return valid[f * joint_count + j] != 0; }
  void resize(std::size_t frames, int joints);
};

// Sequence of a frame from its image name: the parent folder ("test_seq_1/image_0000.png" ->
// "test_seq_1", "./CVAR/P1/000000_depth.png" -> "P1"), else `fallback`.
std::string sequence_of_frame_name(const std::string& frame_name, const std::string& fallback);

// uvd -> xyz through `camera`. A joint is invalid when any value is not finite; for ground truth
// (`depth_must_be_positive`) also when d <= 0, since no pixel reading lies at or behind the camera.
PoseSet pose_set_from_uvd(const UvdTable& table, const Camera& camera, const std::string& joint_set,
                          const std::string& fallback_sequence, bool depth_must_be_positive);

PoseSet concatenate(const std::vector<PoseSet>& parts);
PoseSet select_frames(const PoseSet& poses, const FrameRange& range);
// Maps every frame through `mapping` (e.g. canonical 21 -> icvl 16); a target joint is valid when
// every source joint it uses is.
PoseSet map_joints(const PoseSet& poses, const JointMapping& mapping);

}  // namespace hf::eval
