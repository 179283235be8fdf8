// Hand-computed cases for every metric: joint errors, per-frame reductions, statistics, success
// curves and their areas, cumulative averages.
#include "datasets/core/error.hpp"

#include "eval/error_statistics.hpp"
#include "eval/joint_errors.hpp"
#include "eval/method_evaluation.hpp"
#include "eval/percentile.hpp"
#include "eval/success_curve.hpp"
#include "eval/thresholds.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace hf::eval {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Two frames of two joints; ground truth at the origin-ish, predictions offset by 3-4-5 triangles.
datasets::PoseSet two_by_two(std::initializer_list<double> xyz, std::initializer_list<int> valid) {
  datasets::PoseSet p;
  p.joint_set = "test";
  p.resize(2, 2);
  p.xyz_mm.assign(xyz.begin(), xyz.end());
  p.valid.assign(valid.begin(), valid.end());
  return p;
}

TEST(JointErrors, EuclideanInvalidGroundTruthAndMissingPrediction) {
  const datasets::PoseSet gt = two_by_two({0, 0, 0, 10, 0, 0, 0, 0, 100, 1, 1, 1}, {1, 1, 1, 0});
  const datasets::PoseSet pred = two_by_two({3, 4, 0, 10, 0, 12, 0, 0, 0, 0, 0, 0}, {1, 1, 0, 1});
  const JointErrors e = joint_errors(gt, pred);
  EXPECT_DOUBLE_EQ(e.at(0, 0), 5.0);
  EXPECT_DOUBLE_EQ(e.at(0, 1), 12.0);
  EXPECT_TRUE(std::isinf(e.at(1, 0)));  // ground truth valid, prediction missing: a failure
  EXPECT_TRUE(std::isnan(e.at(1, 1)));  // ground truth invalid: not evaluated
  const std::vector<double> mean = frame_mean_error_mm(e, {0, 1}), max = frame_max_error_mm(e, {0, 1});
  EXPECT_DOUBLE_EQ(mean[0], 8.5);
  EXPECT_DOUBLE_EQ(max[0], 12.0);
  EXPECT_TRUE(std::isinf(mean[1]));
  EXPECT_TRUE(std::isinf(max[1]));
  EXPECT_TRUE(std::isnan(frame_mean_error_mm(e, {1})[1]));  // no evaluated joint in the subset
}

TEST(JointErrors, NanCoordinateInAValidPredictionIsAFailure) {
  const datasets::PoseSet gt = two_by_two({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1});
  datasets::PoseSet pred = gt;
  pred.xyz_mm[4] = kNan;
  EXPECT_TRUE(std::isinf(joint_errors(gt, pred).at(0, 1)));
}

TEST(JointErrors, CountMismatchIsAnError) {
  const datasets::PoseSet gt = two_by_two({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1});
  datasets::PoseSet one;
  one.joint_set = "test";
  one.resize(1, 2);
  EXPECT_THROW(joint_errors(gt, one), core::Error);
}

TEST(ErrorStatistics, MeanMedianStdWithFailuresCountedApart) {
  const std::vector<double> e = {1, 2, 3, 4, kInf, kNan};
  const ErrorStatistics s = error_statistics(e);
  EXPECT_EQ(s.count, 4u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_DOUBLE_EQ(s.mean_mm, 2.5);
  EXPECT_DOUBLE_EQ(s.median_mm, 2.5);
  EXPECT_DOUBLE_EQ(s.std_mm, std::sqrt(1.25));  // population: ((1.5^2 + 0.5^2) * 2) / 4
  EXPECT_DOUBLE_EQ(s.max_mm, 4.0);
  EXPECT_DOUBLE_EQ(error_statistics(std::vector<double>{7, 1, 3}).median_mm, 3.0);
}

TEST(Percentile, InterpolatesLinearlyBetweenClosestRanksAsNumpy) {
  // numpy.percentile([1, 2, 3, 4], [0, 10, 25, 50, 75, 90, 100]) = 1, 1.3, 1.75, 2.5, 3.25, 3.7, 4.
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_EQ(percentile_of_sorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile_of_sorted(v, 0.10), 1.3);
  EXPECT_DOUBLE_EQ(percentile_of_sorted(v, 0.25), 1.75);
  EXPECT_EQ(percentile_of_sorted(v, 0.50), 2.5);
  EXPECT_DOUBLE_EQ(percentile_of_sorted(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(percentile_of_sorted(v, 0.90), 3.7);
  EXPECT_EQ(percentile_of_sorted(v, 1.0), 4.0);
  EXPECT_EQ(percentile_of_sorted(std::vector<double>{5}, 0.9), 5.0);
}

TEST(Percentile, EvenMedianIsExactlyTheMeanOfTheMiddlePair) {
  // Values whose sum rounds: the interpolated median must give the bits of 0.5 * (a + b).
  const double a = 0.1, b = 0.7;
  EXPECT_EQ(percentile_of_sorted(std::vector<double>{0.0, a, b, 1.0}, 0.5), 0.5 * (a + b));
  EXPECT_EQ(error_statistics(std::vector<double>{b, 1.0, 0.0, a}).median_mm, 0.5 * (a + b));
}

TEST(Percentile, EmptyValuesAndOutOfRangeQuantilesAreErrors) {
  EXPECT_THROW(percentile_of_sorted(std::vector<double>{}, 0.5), core::Error);
  EXPECT_THROW(percentile_of_sorted(std::vector<double>{1, 2}, -0.1), core::Error);
  EXPECT_THROW(percentile_of_sorted(std::vector<double>{1, 2}, 1.5), core::Error);
}

TEST(Thresholds, IncludeBothEndsWithoutDrift) {
  const std::vector<double> t = ThresholdRange{}.values_mm();
  ASSERT_EQ(t.size(), 81u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_EQ(t.back(), 80.0);
  const std::vector<double> fine = ThresholdRange{0, 1, 0.1}.values_mm();
  ASSERT_EQ(fine.size(), 11u);
  EXPECT_DOUBLE_EQ(fine[3], 0.3);
  EXPECT_THROW((ThresholdRange{0, 80, 0}.check("thresholds")), core::Error);
  EXPECT_THROW((ThresholdRange{10, 5, 1}.check("thresholds")), core::Error);
}

TEST(SuccessCurve, FractionAtOrBelowEachThresholdAndArea) {
  // Errors 0.5, 1, 2.5 and a failure: at t = 0, 1, 2, 3 the fractions are 0, 2/4, 2/4, 3/4.
  const std::vector<double> e = {2.5, 1.0, kInf, 0.5, kNan};
  const SuccessCurve c = success_curve(e, {0, 1, 2, 3});
  EXPECT_EQ(c.sample_count, 4u);
  ASSERT_EQ(c.fraction.size(), 4u);
  EXPECT_DOUBLE_EQ(c.fraction[0], 0.0);
  EXPECT_DOUBLE_EQ(c.fraction[1], 0.5);  // 1.0 <= 1 counts
  EXPECT_DOUBLE_EQ(c.fraction[2], 0.5);
  EXPECT_DOUBLE_EQ(c.fraction[3], 0.75);  // the failure never succeeds
  // Trapezoids: (0 + .5)/2 + (.5 + .5)/2 + (.5 + .75)/2 = 1.375 over a span of 3.
  EXPECT_DOUBLE_EQ(c.area_under_curve, 1.375 / 3.0);
  EXPECT_DOUBLE_EQ(c.fraction_at(2.5), 0.625);
  EXPECT_THROW(c.fraction_at(4.0), core::Error);
}

TEST(SuccessCurve, PerfectPredictionsHaveUnitArea) {
  const std::vector<double> e(10, 0.0);
  const SuccessCurve c = success_curve(e, ThresholdRange{}.values_mm());
  EXPECT_DOUBLE_EQ(c.area_under_curve, 1.0);
}

TEST(CumulativeMovingAverage, SkipsFailuresAndFramesWithoutGroundTruth) {
  const std::vector<double> cma = cumulative_moving_average({kNan, 2, 4, kInf, 6});
  EXPECT_TRUE(std::isnan(cma[0]));
  EXPECT_DOUBLE_EQ(cma[1], 2.0);
  EXPECT_DOUBLE_EQ(cma[2], 3.0);
  EXPECT_DOUBLE_EQ(cma[3], 3.0);
  EXPECT_DOUBLE_EQ(cma[4], 4.0);
}

}  // namespace
}  // namespace hf::eval
