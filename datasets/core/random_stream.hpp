#pragma once
// The one seeded random stream of handforge. Every random decision of every tool is drawn from a
// stream whose seed is derived from the run's seed and what the numbers are for (a tree and node, a
// frame, a scene) — never from a thread id — so that a fixed seed gives the same output on any
// number of threads. The draws (uniform, integer, Bernoulli, normal) are written out here rather
// than taken from <random>'s distributions, whose outputs differ between standard libraries.
//
// Two engines sit under the same draws, each where it has always been so that outputs stay the same
// bytes: SplitMix64 (Steele, Lea, Flood, OOPSLA 2014) for the short, hashed streams of forest
// training and inference (RandomStream::derive), and xoshiro256** (Blackman & Vigna 2018), seeded
// by SplitMix64, for the long per-frame streams of synthesis (FrameRandomStream).
#include <cmath>
#include <cstdint>
#include <numbers>

namespace hf::core {

// SplitMix64's finaliser: a bijective 64-bit mix.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Advances a SplitMix64 state and returns its next output.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  state += 0x9e3779b97f4a7c15ull;
  return splitmix64_mix(state);
}

struct SplitMix64Engine {
  std::uint64_t state;
  std::uint64_t operator()() { return splitmix64(state); }
};

struct Xoshiro256StarStarEngine {
  std::uint64_t s[4];
  // The state from a 64-bit seed, expanded by SplitMix64 as the generator's authors recommend.
  explicit Xoshiro256StarStarEngine(std::uint64_t seed) {
    for (auto& w : s) w = splitmix64(seed);
  }
  std::uint64_t operator()() {
    const std::uint64_t result = rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
};

template <typename Engine>
class BasicRandomStream {
 public:
  explicit BasicRandomStream(Engine engine) : engine_(engine) {}

  std::uint64_t next() { return engine_(); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; the bias of at most n / 2^64 is
  // irrelevant here).
  std::uint64_t below(std::uint64_t n) { return static_cast<std::uint64_t>((static_cast<unsigned __int128>(next()) * n) >> 64); }
  // Uniform integer in [lo, hi], from one uniform().
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }
  bool bernoulli(double p) { return uniform() < p; }
  // bernoulli(p) as an integer comparison: uniform() < p  <=>  (next() >> 11) < threshold53(p),
  // since uniform() is (next() >> 11) * 2^-53 exactly. The same draw and the same outcome without
  // the conversion to double (per-pixel noise draws it for every hand pixel).
  static std::uint64_t threshold53(double p) {
    if (!(p > 0)) return 0;
    if (p >= 1) return 1ull << 53;
    return static_cast<std::uint64_t>(std::ceil(std::ldexp(p, 53)));
  }
  bool bernoulli53(std::uint64_t threshold) { return (next() >> 11) < threshold; }
  // Standard normal by the Box-Muller transform (one value per call; the pair's second is dropped
  // so that every call consumes the same amount of the stream).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  // Approximately standard normal from one 64-bit draw: the Irwin-Hall sum of four 16-bit uniforms,
  // centred and scaled to unit variance (support +/- 3.46). Per-pixel sensor noise uses it: it
  // costs a few nanoseconds where normal() costs a log and a cosine.
  float fast_normal() {
    const std::uint64_t r = next();
    const float sum = static_cast<float>((r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48));
    return (sum * (1.0f / 65536.0f) - 2.0f) * 1.7320508f;
  }

 private:
  Engine engine_;
};

// What a derived stream is used for; part of the derived seed so that streams never overlap.
enum class StreamPurpose : std::uint64_t {
  kBagging = 1,
  kPixelSampling = 2,
  kNodeCandidates = 3,
  kInference = 4,
  kNodeSubsample = 5,
  kCentroidJitter = 6,  // the holistic regression forest's jittered copies of ρ0 (models/pose_regression)
  kLatentTreeTopology = 20,  // the random latent tree model (models/latent_tree/random_latent_tree.hpp)
  kLrfSubset = 21,           // the LRF's training subsets S_0 … S_{D-1} (models/lrf, Algorithm 1)
  kLrfStageJitter = 22,      // the LRF's jittered vertex positions per stage (models/lrf)
};

// A short stream derived by hashing (seed, group, purpose, id): neighbouring ids are unrelated.
// Forest training uses group = the tree, id = the node or image.
class RandomStream : public BasicRandomStream<SplitMix64Engine> {
 public:
  explicit RandomStream(std::uint64_t state) : BasicRandomStream(SplitMix64Engine{state}) {}
  static RandomStream derive(std::uint64_t seed, std::uint64_t group, StreamPurpose purpose, std::uint64_t id) {
    std::uint64_t h = splitmix64_mix(seed ^ 0x243f6a8885a308d3ull);
    h = splitmix64_mix(h ^ (group + 0x9e3779b97f4a7c15ull));
    h = splitmix64_mix(h ^ (static_cast<std::uint64_t>(purpose) * 0xbf58476d1ce4e5b9ull));
    h = splitmix64_mix(h ^ (id + 0x94d049bb133111ebull));
    return RandomStream(h);
  }
};

// A long stream per (seed, stream index): synthesis draws each frame's pose, scene and noise from
// its own (labeling/synthetic_frames.cpp), so frame i depends only on the seed and i.
class FrameRandomStream : public BasicRandomStream<Xoshiro256StarStarEngine> {
 public:
  FrameRandomStream(std::uint64_t seed, std::uint64_t stream)
      : BasicRandomStream(Xoshiro256StarStarEngine(seed ^ (0xD1B54A32D192ED03ull * (stream + 1)))) {}
};

}  // namespace hf::core
