#pragma once
// N frames of J joints in xyz millimetres (camera frame) with a validity flag per joint: the one
// shape that ground truth is read into (ground_truth.hpp) and that every method's predictions take
// when they are scored, whatever file or loader they came from.
#include "datasets/joint_layout.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hf::datasets {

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

PoseSet concatenate(const std::vector<PoseSet>& parts);
// Frames [begin, end). Throws hf::core::Error when the range is empty or does not fit.
PoseSet select_frames(const PoseSet& poses, std::size_t begin, std::size_t end);
// Maps every frame through `mapping` (e.g. canonical 21 -> icvl 16); a target joint is valid when
// every source joint it uses is.
PoseSet map_joints(const PoseSet& poses, const JointMapping& mapping);

}  // namespace hf::datasets
