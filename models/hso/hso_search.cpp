#include "models/hso/hso_search.hpp"

#include "models/hso/leaf_mixture.hpp"
#include "models/hso/silver_energy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hf::hso {

namespace {
constexpr double kMinScale = 0.5, kMaxScale = 2.0;  // a sampled global scale is kept in this range

struct LayerScratch {
  LeafMixture mixture;
  hand::RigTransforms world;
  std::vector<Eigen::Vector3d> children;
};
}  // namespace

HsoSearch::HsoSearch(const HsoModel& model, std::shared_ptr<const hand::HandKinematics> kinematics, hand::JointLimits limits)
    : model_(model), kinematics_(std::move(kinematics)), limits_(std::move(limits)) {}

Hypothesis HsoSearch::hypothesis(const ObservedFrame& frame, const SearchSettings& s, std::uint64_t seed, std::size_t frame_index, int n) const {
  core::RandomStream rng = core::RandomStream::derive(seed, frame_index, core::StreamPurpose::kInference, static_cast<std::uint64_t>(n));
  Hypothesis h;
  h.pose = kinematics_->rest_pose();
  const Eigen::Vector3d p1 = frame.centroid.xyz_mm;
  LayerScratch sc;
  kinematics_->forward(h.pose, sc.world);
  std::array<double, kMaxThetaDims> theta{}, best_theta{};
  for (int layer = 1; layer <= kLayerCount; ++layer) {
    for (int p : partial_poses_of_layer(layer)) {
      const PartialPoseInfo& info = partial_poses()[p];
      const PartialPoseForest& forest = model_.forests[p];
      const Eigen::Vector3d pl = info.evaluation_joint < 0 ? p1 : Eigen::Vector3d(sc.world[info.evaluation_joint].translation());
      mixture_at(forest, frame, pl, sc.mixture);
      double best = std::numeric_limits<double>::infinity();
      hand::HandPose trial = h.pose;
      for (int m = 0; m < s.samples; ++m) {
        draw_theta(forest, sc.mixture, rng, theta);
        if (p == 1) theta[4] = std::clamp(theta[4], kMinScale, kMaxScale);
        apply_theta(p, theta, p1, trial);
        if (layer >= 3) {
          limits_.clamp(trial);
          theta = theta_of(p, trial, p1);
        }
        sc.children.clear();
        if (p == 0) {
          sc.children.push_back(trial.wrist_position_mm);
        } else {
          kinematics_->forward(trial, sc.world);
          for (int c : info.children) sc.children.push_back(sc.world[c].translation());
        }
        const double e = silver_energy(frame, sc.children, p == 0, s.silver);
        if (e < best) best = e, best_theta = theta;
      }
      apply_theta(p, best_theta, p1, h.pose);
      h.silver += best;
      kinematics_->forward(h.pose, sc.world);
    }
  }
  return h;
}

}  // namespace hf::hso
