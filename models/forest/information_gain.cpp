#include "models/forest/information_gain.hpp"

#include <cmath>

namespace hf::forest {

double weighted_count(const ClassHistogram& h, int class_count, std::span<const double> weights) {
  if (weights.empty()) return static_cast<double>(h.sample_count());
  double w = 0;
  for (int c = 0; c < class_count; ++c) w += weights[c] * h.count(c);
  return w;
}

double shannon_entropy_bits(const ClassHistogram& h, int class_count, std::span<const double> weights) {
  const double total = weighted_count(h, class_count, weights);
  if (total <= 0) return 0.0;
  double e = 0;
  for (int c = 0; c < class_count; ++c) {
    const double n = (weights.empty() ? 1.0 : weights[c]) * h.count(c);
    if (n <= 0) continue;
    const double p = n / total;
    e -= p * std::log2(p);
  }
  return e;
}

double information_gain_bits(const ClassHistogram& parent, const ClassHistogram& left, const ClassHistogram& right,
                             int class_count, std::span<const double> weights) {
  const double wp = weighted_count(parent, class_count, weights);
  if (wp <= 0) return 0.0;
  const double wl = weighted_count(left, class_count, weights), wr = weighted_count(right, class_count, weights);
  return shannon_entropy_bits(parent, class_count, weights) - wl / wp * shannon_entropy_bits(left, class_count, weights) -
         wr / wp * shannon_entropy_bits(right, class_count, weights);
}

}  // namespace hf::forest
