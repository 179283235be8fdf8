#include "synthetic_hands.hpp"

#include "datasets/benchmark_layouts.hpp"

namespace hf::hso::testing {

SyntheticHands::SyntheticHands(std::size_t frames, std::uint64_t seed) {
  labeling::SynthSettings s;
  s.frames = frames;
  s.seed = seed;
  s.noise.model = "none";
  s.sampler.uniform_fraction = 0.0;
  s.sampler.natural_fraction = 0.5;
  s.sampler.gesture_fraction = 0.5;
  generator_ = std::make_unique<labeling::SyntheticFrameGenerator>(s);
  auto renderer = generator_->make_renderer();
  for (std::size_t i = 0; i < frames; ++i) {
    labeling::SyntheticFrame f = generator_->generate(i, *renderer);
    frames_.push_back(std::move(f.frame));
    poses_.emplace_back(f.pose);
  }
}

const datasets::JointLayout& SyntheticHands::layout() const { return datasets::canonical_layout(); }

}  // namespace hf::hso::testing
