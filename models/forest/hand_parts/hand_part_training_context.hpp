#pragma once
// The per-pixel hand-part problem in the engine's terms (training_context.hpp): depth-difference
// features, class histograms, (optionally class-weighted) Shannon information gain.
#include "models/forest/engine/class_histogram.hpp"
#include "models/forest/engine/information_gain.hpp"
#include "models/forest/hand_parts/depth_difference_feature.hpp"
#include "models/forest/hand_parts/depth_probe_block.hpp"
#include "models/forest/hand_parts/pixel_training_set.hpp"

#include <vector>

namespace hf::forest {

class HandPartTrainingContext {
 public:
  using Feature = DepthDifferenceFeature;
  using Statistics = ClassHistogram;

  // class_weights empty: unweighted gain.
  HandPartTrainingContext(const PixelTrainingSet& set, int class_count, double offset_radius_px_m,
                          std::vector<double> class_weights, double unary_fraction = 0.0);

  Feature draw_feature(core::RandomStream& rng) const {
    return draw_depth_difference_feature(rng, radius_px_m_, unary_fraction_);
  }
  float response(const Feature& f, std::uint32_t s) const {
    return depth_difference_at_scale_mm(f, set_.images[set_.image_of[s]], set_.x_px[s], set_.y_px[s], offset_scale_[s]);
  }
  // Block evaluation (BlockResponses), the trainer's inner loop: a block of samples is laid out
  // once (depth_probe_block.hpp) and every candidate feature is evaluated on it in one loop.
  using SampleBlock = DepthProbeBlock;
  void load_block(const std::uint32_t* samples, std::size_t count, SampleBlock& block) const {
    block.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t s = samples[i];
      block.set(i, set_.images[set_.image_of[s]], set_.x_px[s], set_.y_px[s], depth_mm_[s]);
    }
  }
  void responses(const Feature& f, const SampleBlock& block, float* out) const { depth_differences(f, block, out); }
  Statistics empty_statistics() const { return {}; }
  void accumulate(Statistics& h, std::uint32_t s) const { h.add(set_.label[s]); }
  double gain(const Statistics& parent, const Statistics& left, const Statistics& right) const {
    return entropy_.gain_bits(parent, left, right);
  }
  double impurity(const Statistics& h) const { return entropy_.entropy_bits(h); }

  const std::vector<double>& class_weights() const { return weights_; }
  const ClassEntropy& entropy() const { return entropy_; }

 private:
  const PixelTrainingSet& set_;
  double radius_px_m_;
  double unary_fraction_;
  std::vector<double> weights_;  // empty: unweighted
  ClassEntropy entropy_;
  std::vector<ProbeScale> offset_scale_;    // probe_scale(I(x), the image's ratios) per sample, computed once
  std::vector<std::uint16_t> depth_mm_;     // I(x) per sample
};

// Inverse-frequency weights normalised to mean 1 over the classes present (absent classes: 0).
std::vector<double> inverse_frequency_weights(const std::vector<std::uint64_t>& class_counts);

}  // namespace hf::forest
