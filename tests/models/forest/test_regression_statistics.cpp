// Regression in the engine: the target statistics, the covariance-trace gain (Eq. 1 of the holistic
// regression forest), the mean/spread leaf model, and the trainer growing regression trees.
#include "models/forest/engine/class_histogram.hpp"
#include "models/forest/engine/covariance_trace_gain.hpp"
#include "models/forest/engine/regression_leaf.hpp"
#include "models/forest/engine/regression_statistics.hpp"
#include "models/forest/engine/tree_trainer.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <numeric>
#include <omp.h>
#include <vector>

namespace hf::forest {

namespace {
template <std::size_t D>
RegressionStatistics<D> statistics_of(const std::vector<std::array<float, D>>& targets) {
  RegressionStatistics<D> s;
  for (const auto& y : targets) s.add(y);
  return s;
}

template <std::size_t D>
RegressionStatistics<D> merged(RegressionStatistics<D> a, const RegressionStatistics<D>& b) {
  a.merge(b);
  return a;
}

std::vector<std::uint32_t> all_samples(std::size_t n) {
  std::vector<std::uint32_t> s(n);
  std::iota(s.begin(), s.end(), 0u);
  return s;
}

// The sample's x as the only feature; 2-D targets constant on x < 3, 3 <= x < 7 and x >= 7.
struct XCoordinate {
  bool operator==(const XCoordinate&) const = default;
};
constexpr std::array<float, 2> kPieceTarget[3] = {{1.5f, -2.0f}, {4.0f, 0.25f}, {-1.0f, 5.0f}};
int piece_of(float x) { return x < 3 ? 0 : (x < 7 ? 1 : 2); }

struct StepContext {
  using Feature = XCoordinate;
  using Statistics = RegressionStatistics<2>;
  std::vector<float> x;

  Feature draw_feature(core::RandomStream&) const { return {}; }
  float response(const Feature&, std::uint32_t s) const { return x[s]; }
  Statistics empty_statistics() const { return {}; }
  void accumulate(Statistics& st, std::uint32_t s) const { st.add(kPieceTarget[piece_of(x[s])]); }
  double gain(const Statistics& p, const Statistics& l, const Statistics& r) const { return covariance_trace_gain(p, l, r); }
  double impurity(const Statistics& st) const { return covariance_trace(st); }
};
static_assert(TrainingContext<StepContext>);

// Points in the unit square, random projections as features, smooth 3-D targets with noise.
struct Projection {
  float a = 0, b = 0;
  bool operator==(const Projection&) const = default;
};
struct SurfaceContext {
  using Feature = Projection;
  using Statistics = RegressionStatistics<3>;
  std::vector<float> x, y;
  std::vector<std::array<float, 3>> target;

  Feature draw_feature(core::RandomStream& rng) const {
    const double t = rng.uniform(0, 6.283185307179586);
    return {static_cast<float>(std::cos(t)), static_cast<float>(std::sin(t))};
  }
  float response(const Feature& f, std::uint32_t s) const { return f.a * x[s] + f.b * y[s]; }
  Statistics empty_statistics() const { return {}; }
  void accumulate(Statistics& st, std::uint32_t s) const { st.add(target[s]); }
  double gain(const Statistics& p, const Statistics& l, const Statistics& r) const { return covariance_trace_gain(p, l, r); }
  double impurity(const Statistics& st) const { return covariance_trace(st); }
};
static_assert(TrainingContext<SurfaceContext>);

SurfaceContext surface_points(int n) {
  SurfaceContext c;
  core::RandomStream rng(7);
  for (int i = 0; i < n; ++i) {
    const float px = static_cast<float>(rng.uniform()), py = static_cast<float>(rng.uniform());
    c.x.push_back(px), c.y.push_back(py);
    c.target.push_back({static_cast<float>(std::sin(6 * px) + 0.1 * rng.normal()),
                        static_cast<float>(40 * std::cos(5 * py) + rng.normal()),
                        static_cast<float>(px * py + 0.01 * rng.normal())});
  }
  return c;
}
}  // namespace

// Class counts subtract exactly; floating sums do not, so the sweep takes suffix merges for them.
static_assert(ExactlySubtractable<ClassHistogram>);
static_assert(Statistics<RegressionStatistics<3>> && !ExactlySubtractable<RegressionStatistics<3>>);

TEST(RegressionStatistics, MergeOfTwoSetsEqualsAddingTheirUnion) {
  const std::vector<std::array<float, 2>> a = {{1, 2}, {3, -4}}, b = {{0.5f, 8}, {-2, 1}, {6, 0}};
  std::vector<std::array<float, 2>> both = a;
  both.insert(both.end(), b.begin(), b.end());
  const auto m = merged(statistics_of(a), statistics_of(b));
  EXPECT_TRUE(m == statistics_of(both));
  EXPECT_EQ(m.sample_count(), 5u);
  EXPECT_EQ(m.sum(0), 8.5);
  EXPECT_EQ(m.sum_of_squares(1), 85.0);
  auto cleared = m;
  cleared.clear();
  EXPECT_TRUE(cleared == RegressionStatistics<2>{});
}

TEST(CovarianceTraceGain, ChildrenWithTheParentsDistributionGainNothing) {
  const std::vector<std::array<float, 2>> once = {{1, 2}, {3, -1}, {5, 4}};
  std::vector<std::array<float, 2>> twice = once;
  twice.insert(twice.end(), once.begin(), once.end());
  const auto left = statistics_of(once), right = statistics_of(twice), parent = merged(left, right);
  EXPECT_GT(covariance_trace(parent), 1.0);
  EXPECT_NEAR(covariance_trace_gain(parent, left, right), 0.0, 1e-12);
}

TEST(CovarianceTraceGain, ConstantChildrenGainTheParentsWholeTrace) {
  const auto left = statistics_of(std::vector<std::array<float, 3>>(4, {1, 2, 3}));
  const auto right = statistics_of(std::vector<std::array<float, 3>>(6, {-2, 0.5f, 7}));
  const auto parent = merged(left, right);
  EXPECT_EQ(covariance_trace(left), 0.0);
  EXPECT_EQ(covariance_trace(right), 0.0);
  // Var of a two-point distribution with weights 0.4 / 0.6 is 0.24 (a - b)^2 per dimension.
  const double trace = 0.24 * (9.0 + 2.25 + 16.0);
  EXPECT_NEAR(covariance_trace(parent), trace, 1e-12);
  EXPECT_NEAR(covariance_trace_gain(parent, left, right), trace, 1e-12);
}

TEST(CovarianceTraceGain, IsTheSumOfPerDimensionGainsAndTheChildMeansSpread) {
  core::RandomStream rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    RegressionStatistics<3> left, right;
    std::array<RegressionStatistics<1>, 3> left_d, right_d;
    const int n = 2 + static_cast<int>(rng.below(40));
    for (int i = 0; i < n; ++i) {
      const std::array<float, 3> y = {static_cast<float>(rng.normal(0, 3)), static_cast<float>(rng.uniform(-50, 50)),
                                      static_cast<float>(rng.normal(100, 0.5))};
      const bool to_left = i == 0 || (i > 1 && rng.below(2) == 0);  // both children non-empty
      (to_left ? left : right).add(y);
      for (std::size_t d = 0; d < 3; ++d) (to_left ? left_d : right_d)[d].add(std::array<float, 1>{y[d]});
    }
    const auto parent = merged(left, right);
    const double g = covariance_trace_gain(parent, left, right);
    double per_dimension = 0, between = 0;
    for (std::size_t d = 0; d < 3; ++d) {
      per_dimension += covariance_trace_gain(merged(left_d[d], right_d[d]), left_d[d], right_d[d]);
      for (const auto* c : {&left, &right})
        between += static_cast<double>(c->sample_count()) / static_cast<double>(parent.sample_count()) *
                   std::pow(c->mean(d) - parent.mean(d), 2);
    }
    const double tolerance = 1e-9 * (1 + covariance_trace(parent));
    EXPECT_NEAR(g, per_dimension, tolerance);
    // Law of total variance: G = sum_c |S_c| / |S| |mean_c - mean_S|^2 >= 0.
    EXPECT_NEAR(g, between, tolerance);
    EXPECT_GE(g, -tolerance);
  }
}

TEST(RegressionLeaf, KnownSamplesGiveTheirMeanAndSpread) {
  const auto s = statistics_of(std::vector<std::array<float, 3>>{{1, 10, 0}, {3, 10, 0}, {1, 10, 0}, {3, 10, 8}});
  const RegressionLeaf<3> leaf = regression_leaf(s);
  EXPECT_FLOAT_EQ(leaf.mean[0], 2.0f);
  EXPECT_FLOAT_EQ(leaf.mean[1], 10.0f);
  EXPECT_FLOAT_EQ(leaf.mean[2], 2.0f);
  EXPECT_FLOAT_EQ(leaf.spread[0], 1.0f);
  EXPECT_EQ(leaf.spread[1], 0.0f);
  EXPECT_FLOAT_EQ(leaf.spread[2], std::sqrt(12.0f));  // (3 * 2^2 + 6^2) / 4 = 12
}

TEST(RegressionLeaf, LeafWithoutSamplesIsAnError) {
  EXPECT_THROW(regression_leaf(RegressionStatistics<2>{}), core::Error);
}

TEST(RegressionTreeTrainer, RecoversPiecewiseConstantTargets) {
  StepContext c;
  for (int i = 0; i < 600; ++i) c.x.push_back(static_cast<float>(i % 10));
  TreeTrainerSettings s;
  s.stop.max_depth = 10;
  s.stop.min_samples_to_split = 2;
  s.candidate_features = 8;
  s.candidate_thresholds = 16;  // 128 draws per node: every value of x is among the thresholds
  s.seed = 3;
  const auto tree = train_tree(c, all_samples(c.x.size()), s, 0);
  // The two splits at the jumps (x < 3, x < 7) and nothing else: a split inside a piece gains less.
  EXPECT_EQ(tree.table.split_count(), 2u);
  ASSERT_EQ(tree.leaf_statistics.size(), 3u);
  std::vector<float> thresholds;
  for (const auto& n : tree.table.nodes) thresholds.push_back(n.threshold);
  std::sort(thresholds.begin(), thresholds.end());
  EXPECT_EQ(thresholds, (std::vector<float>{3.0f, 7.0f}));
  for (const float x : {0.0f, 2.0f, 2.5f, 3.0f, 5.0f, 6.9f, 7.0f, 9.0f}) {
    const RegressionLeaf<2> leaf = regression_leaf(tree.leaf_statistics[tree.table.find_leaf([&](const XCoordinate&) { return x; })]);
    EXPECT_EQ(leaf.mean, kPieceTarget[piece_of(x)]) << "x " << x;
    EXPECT_EQ(leaf.spread, (std::array<float, 2>{0, 0})) << "x " << x;
  }
  // The root's impurity is the trace of the covariance of all targets.
  RegressionStatistics<2> root;
  for (std::uint32_t i = 0; i < c.x.size(); ++i) c.accumulate(root, i);
  ASSERT_FALSE(tree.levels.empty());
  EXPECT_DOUBLE_EQ(tree.levels[0].mean_impurity, covariance_trace(root));
}

TEST(RegressionTreeTrainer, SameSeedSameRegressionTreeOnAnyThreadCount) {
  const SurfaceContext c = surface_points(20000);
  TreeTrainerSettings s;
  s.stop.max_depth = 12;
  s.stop.min_samples_per_child = 3;
  s.candidate_features = 30;
  s.chunk_samples = 512;  // several blocks per node, and several candidate blocks per job batch
  s.max_jobs_per_batch = 64;
  s.seed = 11;
  const int saved = omp_get_max_threads();
  for (const std::uint32_t scoring : {0u, 3000u}) {  // all samples; subsets at the top levels
    s.max_scoring_samples = scoring;
    std::vector<TrainedTree<Projection, RegressionStatistics<3>>> trees;
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      trees.push_back(train_tree(c, all_samples(c.x.size()), s, 4));
    }
    omp_set_num_threads(saved);
    EXPECT_GT(trees[0].table.split_count(), 100u);
    for (int k : {1, 2}) {
      EXPECT_TRUE(trees[0].table == trees[k].table) << "scoring " << scoring << ", " << k + 1 << " threads";
      EXPECT_TRUE(trees[0].leaf_statistics == trees[k].leaf_statistics);  // the doubles bit for bit
    }
    // Every sample reaches exactly one leaf; the tree explains most of the targets' spread.
    std::uint64_t total = 0;
    double leaf_trace = 0;
    for (const auto& l : trees[0].leaf_statistics) {
      total += l.sample_count();
      leaf_trace += static_cast<double>(l.sample_count()) * covariance_trace(l);
    }
    EXPECT_EQ(total, c.x.size());
    EXPECT_LT(leaf_trace / static_cast<double>(total), 0.1 * trees[0].levels[0].mean_impurity);
  }
  s.max_scoring_samples = 0;
  const auto reference = train_tree(c, all_samples(c.x.size()), s, 4);
  s.seed = 12;
  EXPECT_FALSE(train_tree(c, all_samples(c.x.size()), s, 4).table == reference.table);
}

}  // namespace hf::forest
