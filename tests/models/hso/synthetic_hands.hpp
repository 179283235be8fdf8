#pragma once
// A few synthetic frames of the rigged hand (labeling/synthetic_frames.hpp, ICVL camera, no
// sensor noise) with their poses, as an in-memory frame source for HSO's tests.
#include "datasets/frame.hpp"
#include "labeling/synthetic_frames.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace hf::hso::testing {

class SyntheticHands : public datasets::FrameSource {
 public:
  SyntheticHands(std::size_t frames, std::uint64_t seed);
  std::size_t size() const override { return frames_.size(); }
  datasets::Frame load(std::size_t i) const override { return frames_.at(i); }
  const datasets::JointLayout& layout() const override;
  datasets::Camera camera() const override { return generator_->camera(); }
  std::string name() const override { return "synthetic hands"; }

  const std::vector<std::optional<hand::HandPose>>& poses() const { return poses_; }
  std::shared_ptr<const hand::HandKinematics> kinematics() const { return generator_->kinematics(); }

 private:
  std::unique_ptr<labeling::SyntheticFrameGenerator> generator_;
  std::vector<datasets::Frame> frames_;
  std::vector<std::optional<hand::HandPose>> poses_;
};

}  // namespace hf::hso::testing
