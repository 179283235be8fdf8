#pragma once
// One stage of the LRF in the forest engine's terms (models/forest/engine/training_context.hpp): a
// sample is a frame and a point ρ (a vertex position, jittered), the feature is Eq. 5,
//   f(ρ_i; I) = I(ρ_i + u / I(ρ0)) − I(ρ_i + v / I(ρ0)),
// centred at ρ_i's projection with the offsets normalised by the depth of ρ0 (not of ρ_i), and the
// target is 6-D: the offsets of vertex i's two children from ρ (Eq. 6's two 3-D child offsets). The
// split objective Eq. 6 is the reduction of the trace of their covariance over both children,
// G = tr(Σ_S) − Σ_{c∈{L,R}} |S_c|/|S| tr(Σ_{S_c}) on the 6-D targets (covariance_trace_gain.hpp).
// The error regressor trains the same context on residual targets.
#include "models/forest/engine/covariance_trace_gain.hpp"
#include "models/forest/engine/regression_statistics.hpp"
#include "models/forest/engine/training_context.hpp"
#include "models/lrf/lrf_forest.hpp"
#include "models/lrf/lrf_training_set.hpp"
#include "models/pose_regression/centred_depth_feature.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace hf::lrf {

struct StageSamples {
  std::vector<std::uint32_t> frame;                    // index into LrfTrainingSet::frames
  std::vector<pose_regression::FeatureCentre> centre;  // ρ's projection, scale of I(ρ0)
  std::vector<std::array<float, kDivisionDimensions>> target_mm;
  std::size_t size() const { return frame.size(); }
};

class StageContext {
 public:
  using Feature = forest::DepthDifferenceFeature;
  using Statistics = forest::RegressionStatistics<kDivisionDimensions>;

  StageContext(const LrfTrainingSet& set, const StageSamples& samples, double offset_radius_px_m, double unary_fraction)
      : set_(set), samples_(samples), radius_px_m_(offset_radius_px_m), unary_fraction_(unary_fraction) {}

  Feature draw_feature(core::RandomStream& rng) const { return forest::draw_depth_difference_feature(rng, radius_px_m_, unary_fraction_); }
  float response(const Feature& f, std::uint32_t s) const {
    return pose_regression::centred_depth_difference_mm(f, set_.frames[samples_.frame[s]].image, samples_.centre[s]);
  }
  Statistics empty_statistics() const { return {}; }
  void accumulate(Statistics& st, std::uint32_t s) const {
    st.add(std::span<const float, kDivisionDimensions>(samples_.target_mm[s].data(), kDivisionDimensions));
  }
  double gain(const Statistics& parent, const Statistics& left, const Statistics& right) const {
    return forest::covariance_trace_gain(parent, left, right);
  }
  double impurity(const Statistics& st) const { return forest::covariance_trace(st); }

 private:
  const LrfTrainingSet& set_;
  const StageSamples& samples_;
  double radius_px_m_, unary_fraction_;
};

static_assert(forest::TrainingContext<StageContext>);

}  // namespace hf::lrf
