#pragma once
// The contract between the forest engine and a problem (after Sherwood's Interfaces.h, in C++20
// concepts). The engine (tree_trainer.hpp) grows trees; everything that knows about depth images,
// labels or offsets lives in the problem's TrainingContext:
//
//   Feature     the parameters of one split test (e.g. two depth-difference offsets). Drawn at
//               random per node, stored per split node in the model file.
//   response    the scalar a feature gives on a training sample; samples go left when
//               response < threshold.
//   Statistics  the aggregator of a set of samples: a class histogram (class_histogram.hpp) or the
//               sums of D-dimensional targets (regression_statistics.hpp). The context adds a
//               sample to it (accumulate); the engine default-constructs, copies, clears and merges
//               them, always in an order fixed by the samples and bins (never by the threads), so
//               floating-point statistics give the same tree on any thread count too.
//   gain        the split objective: the score of splitting `parent` into `left` and `right`
//               (information gain for classification, information_gain.hpp; the reduction of the
//               trace of the covariance for regression, covariance_trace_gain.hpp).
//   impurity    the objective's measure of a single set (entropy, covariance trace); recorded per
//               depth as a training metric.
//
// Leaf models are made by the problem from the Statistics of each leaf after training (the engine
// returns them), and termination is a TerminationRule (termination_rule.hpp), so neither touches
// the training loop. A context must be safe to call concurrently from several threads (const).
#include "datasets/core/random_stream.hpp"

#include <concepts>
#include <cstddef>
#include <cstdint>

namespace hf::forest {

template <typename S>
concept Statistics = std::semiregular<S> && requires(S s, const S& o) {
  { s.merge(o) };
  { s.clear() };
  { o.sample_count() } -> std::convertible_to<std::uint64_t>;
};

// Optional: statistics that remove a contained subset exactly (integer counts) offer subtract(); the
// trainer's threshold sweep then takes right = parent - left instead of suffix merges. Statistics
// whose subtraction rounds (floating-point sums) must not offer it.
template <typename S>
concept ExactlySubtractable = Statistics<S> && requires(S s, const S& o) { s.subtract(o); };

template <typename C>
concept TrainingContext = requires(const C& c, core::RandomStream& rng, const typename C::Feature& f,
                                   typename C::Statistics& s, const typename C::Statistics& cs, std::uint32_t sample) {
  typename C::Feature;
  requires Statistics<typename C::Statistics>;
  { c.draw_feature(rng) } -> std::same_as<typename C::Feature>;
  { c.response(f, sample) } -> std::convertible_to<float>;
  { c.empty_statistics() } -> std::same_as<typename C::Statistics>;
  { c.accumulate(s, sample) };
  { c.gain(cs, cs, cs) } -> std::convertible_to<double>;
  { c.impurity(cs) } -> std::convertible_to<double>;
};

// Optional: a context may evaluate features on blocks of samples. The trainer lays a block of a
// node's samples out once (load_block) and then evaluates every candidate feature on the whole
// block in one call (responses, writing sample i's response to out[i]), so that the inner loop
// runs inside the context over a layout it chose (e.g. structure of arrays for SIMD probes). It
// must return exactly what response() returns.
template <typename C>
concept BlockResponses = requires(const C& c, const typename C::Feature& f, const std::uint32_t* samples,
                                  std::size_t count, typename C::SampleBlock& block,
                                  const typename C::SampleBlock& loaded, float* out) {
  { c.load_block(samples, count, block) };
  { c.responses(f, loaded, out) };
};

}  // namespace hf::forest
