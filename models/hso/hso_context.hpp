#pragma once
// One partial pose's forest in the engine's terms (models/forest/engine/training_context.hpp): a
// sample is a feature centre at (jittered) p_l's projection with its child offsets ζ as the
// D-dimensional target; features are Eq. 5 depth differences normalised by p_l's depth
// (pose_regression/centred_depth_feature.hpp); the split objective is Eq. 6, the reduction of ζ's
// variance, i.e. of the trace of its covariance (covariance_trace_gain.hpp).
#include "models/forest/engine/covariance_trace_gain.hpp"
#include "models/forest/engine/regression_statistics.hpp"
#include "models/forest/engine/training_context.hpp"
#include "models/hso/hso_training_set.hpp"

#include <span>

namespace hf::hso {

template <std::size_t D>
class PartialPoseContext {
 public:
  using Feature = forest::DepthDifferenceFeature;
  using Statistics = forest::RegressionStatistics<D>;

  PartialPoseContext(const HsoTrainingSet& set, const PartialPoseSamples& samples, double offset_radius_px_m, double unary_fraction)
      : set_(set), samples_(samples), radius_px_m_(offset_radius_px_m), unary_fraction_(unary_fraction) {
    if (static_cast<std::size_t>(samples.zeta_dims) != D) throw core::Error("HSO context: the samples' offsets are not of the forest's dimension");
  }

  Feature draw_feature(core::RandomStream& rng) const { return forest::draw_depth_difference_feature(rng, radius_px_m_, unary_fraction_); }
  float response(const Feature& f, std::uint32_t s) const {
    return pose_regression::centred_depth_difference_mm(f, set_.images[samples_.image_of[s]], samples_.centre[s]);
  }
  Statistics empty_statistics() const { return {}; }
  void accumulate(Statistics& st, std::uint32_t s) const { st.add(std::span<const float, D>(samples_.zeta_mm.data() + std::size_t{s} * D, D)); }
  double gain(const Statistics& parent, const Statistics& left, const Statistics& right) const {
    return forest::covariance_trace_gain(parent, left, right);
  }
  double impurity(const Statistics& st) const { return forest::covariance_trace(st); }

 private:
  const HsoTrainingSet& set_;
  const PartialPoseSamples& samples_;
  double radius_px_m_, unary_fraction_;
};

static_assert(forest::TrainingContext<PartialPoseContext<3>>);

}  // namespace hf::hso
