#pragma once
// A small, portable random generator seeded per frame: splitmix64 (Steele, Lea & Flood 2014) turns
// (seed, frame index) into the state of a xoshiro256** generator (Blackman & Vigna 2018). Frame i's
// numbers depend only on the seed and i, never on the thread that draws them, so outputs do not
// depend on the number of threads; the distributions are written out here so that they do not
// depend on the standard library either.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace hf {

inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class FrameRng {
 public:
  FrameRng(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t sm = seed ^ (0xD1B54A32D192ED03ull * (stream + 1));
    for (auto& w : s_) w = splitmix64(sm);
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }
  bool bernoulli(double p) { return uniform() < p; }
  // bernoulli(p) as an integer comparison: uniform() < p  <=>  (next() >> 11) < threshold53(p), since
  // uniform() is (next() >> 11) * 2^-53 exactly. The same draw and the same outcome, without the
  // conversion to double (per-pixel noise draws it for every hand pixel).
  static std::uint64_t threshold53(double p) {
    if (!(p > 0)) return 0;
    if (p >= 1) return 1ull << 53;
    return static_cast<std::uint64_t>(std::ceil(std::ldexp(p, 53)));
  }
  bool below(std::uint64_t threshold) { return (next() >> 11) < threshold; }
  // Standard normal by the Box-Muller transform (one value per call; the pair's second is dropped
  // so that every call consumes the same amount of the stream).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  // Approximately standard normal from one 64-bit draw: the Irwin-Hall sum of four 16-bit uniforms,
  // centred and scaled to unit variance (support +/- 3.46). Per-pixel sensor noise uses it: it costs
  // a few nanoseconds where normal() costs a log and a cosine.
  float fast_normal() {
    const std::uint64_t r = next();
    const float sum = static_cast<float>((r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48));
    return (sum * (1.0f / 65536.0f) - 2.0f) * 1.7320508f;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace hf
