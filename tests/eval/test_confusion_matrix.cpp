#include "eval/confusion_matrix.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace hf::eval {

TEST(ConfusionMatrix, PerClassAndMeanAccuracy) {
  ConfusionMatrix m(3);
  for (int i = 0; i < 8; ++i) m.add(0, 0);
  m.add(0, 1), m.add(0, 2);  // class 0: 8 / 10
  m.add(1, 1), m.add(1, 0);  // class 1: 1 / 2
  m.add(2, 7);               // class 2: predicted outside the classes: wrong
  m.add(9, 0);               // truth outside: not scored
  EXPECT_EQ(m.total(), 13u);
  EXPECT_DOUBLE_EQ(m.class_accuracy(0), 0.8);
  EXPECT_DOUBLE_EQ(m.class_accuracy(1), 0.5);
  EXPECT_DOUBLE_EQ(m.class_accuracy(2), 0.0);
  EXPECT_DOUBLE_EQ(m.mean_class_accuracy(), (0.8 + 0.5 + 0.0) / 3);
  EXPECT_DOUBLE_EQ(m.pixel_accuracy(), 9.0 / 13);
  EXPECT_EQ(m.to_json()["confusion_counts_truth_rows_predicted_columns"][0][1], 1);
  ConfusionMatrix e(2);
  EXPECT_TRUE(std::isnan(e.mean_class_accuracy()));
}

}  // namespace hf::eval
