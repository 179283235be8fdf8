#pragma once
// Deterministic random streams for forest training. Every random decision is drawn from a stream
// whose seed is derived from (run seed, tree, purpose, node or image id) — never from a thread id —
// so that a fixed seed grows the same forest on any number of threads. The generator is
// SplitMix64 (Steele, Lea, Flood, OOPSLA 2014) and the uniform draws are written out here rather
// than taken from <random>'s distributions, whose outputs differ between standard libraries.
#include <cstdint>

namespace hf::forest {

// What a stream is used for; part of the derived seed so that streams never overlap.
enum class StreamPurpose : std::uint64_t { kBagging = 1, kPixelSampling = 2, kNodeCandidates = 3, kInference = 4,
                                          kNodeSubsample = 5 };

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : state_(seed) {}
  // The stream for (seed, tree, purpose, id): a hash of all four, so neighbouring ids are unrelated.
  static RandomStream derive(std::uint64_t seed, std::uint64_t tree, StreamPurpose purpose, std::uint64_t id) {
    std::uint64_t h = mix(seed ^ 0x243f6a8885a308d3ull);
    h = mix(h ^ (tree + 0x9e3779b97f4a7c15ull));
    h = mix(h ^ (static_cast<std::uint64_t>(purpose) * 0xbf58476d1ce4e5b9ull));
    h = mix(h ^ (id + 0x94d049bb133111ebull));
    return RandomStream(h);
  }

  std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ull;
    return mix(state_);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; the tiny bias is irrelevant here).
  std::uint64_t below(std::uint64_t n) {
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(next()) * n) >> 64);
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

}  // namespace hf::forest
