#pragma once
// HSO's search (Tang et al. 2015, §3.3, Algorithm 1), one frame:
//   for each of N hypotheses (its own random stream (seed, frame, kInference, n)):
//     layer 1: the wrist forest's mixture at p_1 = CoM(Z); M samples of the wrist; the silver-best kept
//     layer 2: the rotation forest's mixture at the wrist; M samples of (quaternion, scale); FK of the
//              palm joints; the silver-best kept
//     layer 3: per digit, the forest at its base joint (FK of the pose so far); M samples of its two
//              base angles (within the joint limits); FK of the next joint; the silver-best kept
//     layer 4: per digit, the forest at the layer-3 child; M samples of its two distal angles; FK of
//              the next joint and the tip; the silver-best kept
//   the N full hypotheses, the layers' silver-best partial poses concatenated, are ranked by the
//   golden energy (Eq. 1), any callable of this GoldenEnergy concept, and the lowest wins.
// The golden energy renders, so it lives where the renderer may be included (eval/predict/
// hso_golden_energy.hpp); this file knows only its signature. Articulation not yet sampled stays at
// the rig's bind angles, bone lengths at the rig's.
#include "datasets/core/random_stream.hpp"
#include "models/hand/hand_kinematics.hpp"
#include "models/hand/joint_limits.hpp"
#include "models/hso/hso_model.hpp"
#include "models/hso/observed_frame.hpp"

#include <concepts>
#include <limits>
#include <memory>
#include <vector>

namespace hf::hso {

template <typename G>
concept GoldenEnergy = requires(G& g, const hand::HandPose& pose) {
  { g(pose) } -> std::convertible_to<double>;
};

struct Hypothesis {
  hand::HandPose pose;
  double silver = 0;  // Σ over the 12 partial poses of the kept samples' silver energies
};

struct SearchResult {
  bool valid = false;  // false: no hand in the frame
  hand::HandPose pose;
  double golden = std::numeric_limits<double>::infinity();
  int chosen = -1;
  std::vector<Hypothesis> hypotheses;
};

class HsoSearch {
 public:
  HsoSearch(const HsoModel& model, std::shared_ptr<const hand::HandKinematics> kinematics, hand::JointLimits limits);

  const hand::HandKinematics& kinematics() const { return *kinematics_; }
  // Hypothesis n of the frame: the four layers, M samples each.
  Hypothesis hypothesis(const ObservedFrame& frame, const SearchSettings& s, std::uint64_t seed, std::size_t frame_index, int n) const;

  template <GoldenEnergy G>
  SearchResult search(const ObservedFrame& frame, const SearchSettings& s, std::uint64_t seed, std::size_t frame_index, G&& golden) const {
    SearchResult r;
    if (!frame.centroid.valid) return r;
    r.valid = true;
    for (int n = 0; n < s.hypotheses; ++n) {
      r.hypotheses.push_back(hypothesis(frame, s, seed, frame_index, n));
      const double e = golden(r.hypotheses.back().pose);
      if (e < r.golden) r.golden = e, r.chosen = n;
    }
    r.pose = r.hypotheses[static_cast<std::size_t>(r.chosen)].pose;
    return r;
  }

 private:
  const HsoModel& model_;
  std::shared_ptr<const hand::HandKinematics> kinematics_;
  hand::JointLimits limits_;
};

}  // namespace hf::hso
