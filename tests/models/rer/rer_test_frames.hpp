#pragma once
// Frames the RER tests make themselves: ICVL-camera depth images of a tilted plane with a sphere on
// it, in memory, and a small RER model of random tiers (no training) for the file tests.
#include "datasets/frame.hpp"
#include "models/rer/rer_model.hpp"

#include <vector>

namespace hf::rer::testing {

class MemoryFrames final : public datasets::FrameSource {
 public:
  explicit MemoryFrames(std::vector<datasets::Frame> frames) : frames_(std::move(frames)) {}
  std::size_t size() const override { return frames_.size(); }
  datasets::Frame load(std::size_t i) const override { return frames_.at(i); }
  const datasets::JointLayout& layout() const override;
  datasets::Camera camera() const override { return frames_.front().camera; }
  std::string name() const override { return "memory frames"; }

 private:
  std::vector<datasets::Frame> frames_;
};

// Frame i: a plane at ~400 mm with a sphere of radius 30 mm centred at `sphere_mm` (i-th of a fixed set).
std::vector<datasets::Frame> sphere_frames(int n);
// The canonical 21 joints: a small cross around the sphere centre of frame i (the "truth").
Eigen::Matrix3Xd truth_joints(int i);

// A model of `tiers` random tiers, f features per joint, c components.
RerModel random_model(int tiers, int features_per_joint, int components);

}  // namespace hf::rer::testing
