#include "models/forest/engine/information_gain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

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

namespace {
// n log2 n for the counts that occur in nodes; larger counts are computed directly.
constexpr std::uint32_t kTableSize = 1u << 16;
const std::vector<double>& n_log2_n_table() {
  static const std::vector<double> table = [] {
    std::vector<double> t(kTableSize, 0.0);
    for (std::uint32_t n = 1; n < kTableSize; ++n) t[n] = n * std::log2(static_cast<double>(n));
    return t;
  }();
  return table;
}
double n_log2_n(std::uint32_t n, const std::vector<double>& table) {
  return n < kTableSize ? table[n] : n * std::log2(static_cast<double>(n));
}
}  // namespace

ClassEntropy::ClassEntropy(int class_count, std::vector<double> weights)
    : classes_(class_count), weights_(std::move(weights)) {
  if (weights_.empty()) weights_.assign(class_count, 1.0);
  for (double w : weights_) log2_weights_.push_back(w > 0 ? std::log2(w) : 0.0);
  n_log2_n_table();
}

double ClassEntropy::weighted_n_log_n(const ClassHistogram& h, double* total) const {
  const auto& table = n_log2_n_table();
  double w_sum = 0, terms = 0;
  for (int c = 0; c < classes_; ++c) {
    const std::uint32_t n = h.count(c);
    if (n == 0 || weights_[c] <= 0) continue;
    w_sum += weights_[c] * n;
    terms += weights_[c] * (n * log2_weights_[c] + n_log2_n(n, table));
  }
  *total = w_sum;
  return w_sum > 0 ? w_sum * std::log2(w_sum) - terms : 0.0;
}

double ClassEntropy::weighted_count(const ClassHistogram& h) const {
  double w = 0;
  for (int c = 0; c < classes_; ++c) w += weights_[c] * h.count(c);
  return w;
}

double ClassEntropy::entropy_bits(const ClassHistogram& h) const {
  double w = 0;
  const double wh = weighted_n_log_n(h, &w);
  return w > 0 ? std::max(0.0, wh / w) : 0.0;
}

double ClassEntropy::gain_bits(const ClassHistogram& parent, const ClassHistogram& left, const ClassHistogram& right) const {
  double wp = 0, wl = 0, wr = 0;
  const double hp = weighted_n_log_n(parent, &wp);
  if (wp <= 0) return 0.0;
  const double hl = weighted_n_log_n(left, &wl), hr = weighted_n_log_n(right, &wr);
  return (hp - hl - hr) / wp;
}

}  // namespace hf::forest
