#pragma once
// The classification split objective: Shannon-entropy information gain over class labels,
//   G = H(S) - sum_{i in {L, R}} |S_i| / |S| H(S_i),  H(S) = -sum_c p(c) log2 p(c)
// (Shotton et al., CVPR 2011, Eq. 3-4; Keskin et al., ECCV 2012). Optional per-class weights
// replace counts by weighted counts (class-balanced training, so that small parts such as the
// fingertips are not drowned by the palm); with all weights 1 this is the plain gain.
#include "models/forest/engine/class_histogram.hpp"

#include <span>
#include <vector>

namespace hf::forest {

// Entropy in bits of the (weighted) class distribution of `h` over `class_count` classes;
// `weights` empty means weight 1 for every class.
double shannon_entropy_bits(const ClassHistogram& h, int class_count, std::span<const double> weights = {});

// Weighted count of `h` (its sample count when `weights` is empty).
double weighted_count(const ClassHistogram& h, int class_count, std::span<const double> weights = {});

double information_gain_bits(const ClassHistogram& parent, const ClassHistogram& left, const ClassHistogram& right,
                             int class_count, std::span<const double> weights = {});

// The same quantities for the training loop, where they are evaluated for every candidate
// threshold: with W = sum_c w_c n_c, W H = W log2 W - sum_c w_c (n_c log2 w_c + n_c log2 n_c), so a
// histogram costs one logarithm plus table look-ups of n log2 n instead of one logarithm per class.
class ClassEntropy {
 public:
  explicit ClassEntropy(int class_count, std::vector<double> weights = {});
  double weighted_count(const ClassHistogram& h) const;
  double entropy_bits(const ClassHistogram& h) const;
  double gain_bits(const ClassHistogram& parent, const ClassHistogram& left, const ClassHistogram& right) const;
  const std::vector<double>& weights() const { return weights_; }

 private:
  double weighted_n_log_n(const ClassHistogram& h, double* total) const;  // W H in bits·count
  int classes_;
  std::vector<double> weights_, log2_weights_;
};

}  // namespace hf::forest
