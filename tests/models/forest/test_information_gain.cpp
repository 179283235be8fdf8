#include "models/forest/engine/information_gain.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

namespace hf::forest {

namespace {
ClassHistogram histogram(const std::vector<int>& counts) {
  ClassHistogram h;
  for (std::size_t c = 0; c < counts.size(); ++c)
    for (int k = 0; k < counts[c]; ++k) h.add(static_cast<int>(c));
  return h;
}
}  // namespace

TEST(InformationGain, EntropyOfHandComputedHistograms) {
  EXPECT_DOUBLE_EQ(shannon_entropy_bits(histogram({4, 4}), 2), 1.0);
  EXPECT_DOUBLE_EQ(shannon_entropy_bits(histogram({8, 0}), 2), 0.0);
  EXPECT_DOUBLE_EQ(shannon_entropy_bits(histogram({2, 2, 2, 2}), 4), 2.0);
  // -(3/4 log2 3/4 + 1/4 log2 1/4) = 0.811278...
  EXPECT_NEAR(shannon_entropy_bits(histogram({3, 1}), 2), 0.8112781244591328, 1e-12);
  EXPECT_DOUBLE_EQ(shannon_entropy_bits(ClassHistogram{}, 2), 0.0);
}

TEST(InformationGain, GainOfHandComputedSplits) {
  // A perfect split of a balanced two-class node gains one bit.
  EXPECT_DOUBLE_EQ(information_gain_bits(histogram({4, 4}), histogram({4, 0}), histogram({0, 4}), 2), 1.0);
  // [3,1] | [1,3]: 1 - 0.811278 = 0.188722.
  EXPECT_NEAR(information_gain_bits(histogram({4, 4}), histogram({3, 1}), histogram({1, 3}), 2), 0.1887218755408672,
              1e-12);
  // A split that keeps the class ratio gains nothing.
  EXPECT_NEAR(information_gain_bits(histogram({4, 4}), histogram({2, 2}), histogram({2, 2}), 2), 0.0, 1e-12);
  // Unequal children: parent [6,2] (H = 0.811278) -> [6,0] and [0,2]: gain = H(parent).
  EXPECT_NEAR(information_gain_bits(histogram({6, 2}), histogram({6, 0}), histogram({0, 2}), 2), 0.8112781244591328,
              1e-12);
}

TEST(InformationGain, ClassWeightsActAsCounts) {
  // Weights (1, 3) make [3,1] count as [3,3]: entropy one bit; the same as counting [3,3].
  const std::vector<double> w = {1.0, 3.0};
  EXPECT_DOUBLE_EQ(shannon_entropy_bits(histogram({3, 1}), 2, w), 1.0);
  EXPECT_DOUBLE_EQ(weighted_count(histogram({3, 1}), 2, w), 6.0);
  EXPECT_NEAR(information_gain_bits(histogram({3, 1}), histogram({3, 0}), histogram({0, 1}), 2, w), 1.0, 1e-12);
}

TEST(InformationGain, TableDrivenEntropyMatchesTheDefinition) {
  const std::vector<double> w = {0.5, 2.0, 1.0, 0.0};
  const ClassEntropy plain(4), weighted(4, w);
  const ClassHistogram p = histogram({300, 17, 90000, 0}), l = histogram({250, 2, 10, 0}), r = histogram({50, 15, 89990, 0});
  EXPECT_NEAR(plain.entropy_bits(p), shannon_entropy_bits(p, 4), 1e-9);
  EXPECT_NEAR(weighted.entropy_bits(p), shannon_entropy_bits(p, 4, w), 1e-9);
  EXPECT_NEAR(plain.gain_bits(p, l, r), information_gain_bits(p, l, r, 4), 1e-9);
  EXPECT_NEAR(weighted.gain_bits(p, l, r), information_gain_bits(p, l, r, 4, w), 1e-9);
  EXPECT_DOUBLE_EQ(weighted.weighted_count(p), weighted_count(p, 4, w));
  EXPECT_DOUBLE_EQ(plain.gain_bits(histogram({4, 4}), histogram({4, 0}), histogram({0, 4})), 1.0);
}

}  // namespace hf::forest
