// The search's parts: the kd-tree is exact, a database entry's own image finds that entry, the
// stages return poses of the database, PCA is orthonormal, farthest-point sampling spreads out,
// Levenberg–Marquardt solves least squares, and the normalised query is metric.
#include "models/retrieval/farthest_point_sampling.hpp"
#include "models/retrieval/kd_tree.hpp"
#include "models/retrieval/levenberg_marquardt.hpp"
#include "models/retrieval/pca.hpp"
#include "models/retrieval/retrieval_search.hpp"
#include "models/retrieval/tiny_image.hpp"
#include "toy_database.hpp"

#include "datasets/camera.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/random_stream.hpp"
#include "models/hand/hand_pose.hpp"

#include <gtest/gtest.h>
#include <limits>

namespace hf::retrieval {
namespace {

TEST(KdTree, ExactAgainstBruteForce) {
  core::FrameRandomStream rng(4, 1);
  Eigen::MatrixXf points(500, 6);
  for (Eigen::Index i = 0; i < points.size(); ++i) points.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  const KdTree tree(points);
  for (int q = 0; q < 20; ++q) {
    Eigen::VectorXf x(6);
    for (int k = 0; k < 6; ++k) x(k) = static_cast<float>(rng.uniform(-1, 1));
    const std::vector<Neighbour> nn = tree.nearest(x.data(), 5);
    ASSERT_EQ(nn.size(), 5u);
    std::vector<std::pair<float, int>> brute;
    for (int i = 0; i < 500; ++i) brute.emplace_back((points.row(i).transpose() - x).squaredNorm(), i);
    std::sort(brute.begin(), brute.end());
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(nn[k].index, static_cast<std::uint32_t>(brute[k].second));
      EXPECT_NEAR(nn[k].distance_sq, brute[k].first, 1e-5);
    }
  }
}

TEST(RetrievalSearch, DatabaseEntryFindsItself) {
  const RetrievalDatabase db = testing::toy_database(120, 60, 3);
  const SearchIndex index = build_search_index(db);
  for (SearchStage stage : {SearchStage::kKdTree, SearchStage::kChamfer}) {
    SearchSettings s;
    s.stage = stage;
    s.neighbours = 8, s.rerank_keep = 4, s.clusters = 2;
    RetrievalTracker tracker(db, index, s);
    for (std::size_t e = 0; e < db.small_size(); e += 7) {
      NormalisedQuery q;
      std::copy_n(db.tiny_of_small(e), kTinyPixels, q.tiny.begin());
      q.edges = tiny_edges(q.tiny, db.tiny);
      tracker.reset();
      const SearchResult r = tracker.search(q);
      ASSERT_TRUE(r.hand);
      EXPECT_EQ(r.best_small, e) << to_string(stage);
      if (stage == SearchStage::kChamfer) {
        EXPECT_FLOAT_EQ(r.best_chamfer_px, 0.0f);
      }
      EXPECT_TRUE(r.pose_mm.isApprox(db.joints_of(db.small_entries[e]))) << to_string(stage) << " entry " << e;
    }
  }
}

TEST(RetrievalSearch, LaterStagesStayNearTheDatabase) {
  const RetrievalDatabase db = testing::toy_database(200, 80, 5);
  const SearchIndex index = build_search_index(db);
  SearchSettings s;
  s.neighbours = 16, s.rerank_keep = 8, s.clusters = 3, s.samples_per_cluster = 6;
  for (SearchStage stage : {SearchStage::kBlend, SearchStage::kRefine}) {
    s.stage = stage;
    RetrievalTracker tracker(db, index, s);
    for (int frame = 0; frame < 4; ++frame) {
      NormalisedQuery q;
      q.tiny = testing::ellipse_image(32 + frame, 31, 14, 10, 1.0);
      q.edges = tiny_edges(q.tiny, db.tiny);
      const SearchResult r = tracker.search(q);
      ASSERT_EQ(r.pose_mm.size(), 3 * db.joint_count);
      ASSERT_TRUE(r.pose_mm.allFinite());
      // Within the span of the database's poses: no farther from its nearest entry than entries are apart.
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t e = 0; e < db.size(); ++e) nearest = std::min(nearest, pose_distance_sq(r.pose_mm, db.joints_of(e)));
      EXPECT_LT(std::sqrt(nearest), 20.0) << to_string(stage) << " frame " << frame;
      if (stage == SearchStage::kRefine) {
        EXPECT_GT(r.samples, 0u);
      }
    }
  }
}

TEST(RetrievalSearch, SettingsOutOfRangeAreRefused) {
  const RetrievalDatabase db = testing::toy_database(20, 10, 1);
  const SearchIndex index = build_search_index(db);
  SearchSettings s;
  s.neighbours = 4, s.rerank_keep = 8;
  EXPECT_THROW(RetrievalTracker tracker(db, index, s), core::Error);
  EXPECT_THROW(search_stage("magic"), core::Error);
}

TEST(Pca, AxesAreOrthonormalAndOrdered) {
  core::FrameRandomStream rng(2, 3);
  Eigen::MatrixXf rows(40, 10);
  for (Eigen::Index r = 0; r < 40; ++r)
    for (Eigen::Index c = 0; c < 10; ++c) rows(r, c) = static_cast<float>(rng.normal() * (10 - c));
  const Pca p = fit_pca(rows, 4);
  ASSERT_EQ(p.dimension(), 4);
  EXPECT_TRUE((p.axes.transpose() * p.axes).isApprox(Eigen::MatrixXf::Identity(4, 4), 1e-4f));
  for (int c = 1; c < 4; ++c) EXPECT_GE(p.variance(c - 1), p.variance(c));
  EXPECT_TRUE(p.project(p.mean).isZero(1e-4f));
  // A row inside the span comes back whole.
  const Eigen::VectorXf x = p.reconstruct(Eigen::Vector4f(1, -2, 0.5f, 3));
  EXPECT_TRUE(p.reconstruct(p.project(x)).isApprox(x, 1e-4f));
}

TEST(FarthestPointSampling, SpreadsOutAndStartsAtTheFirst) {
  core::FrameRandomStream rng(8, 2);
  Eigen::MatrixXf poses = Eigen::MatrixXf::Zero(60, hand::kPoseDofs);
  for (Eigen::Index r = 0; r < 60; ++r)
    for (int k = hand::kGlobalDofs; k < hand::kPoseDofs; ++k) poses(r, k) = static_cast<float>(rng.uniform(-1, 1));
  const std::vector<std::uint32_t> chosen = farthest_point_sample(poses, 10);
  ASSERT_EQ(chosen.size(), 10u);
  EXPECT_EQ(chosen[0], 0u);
  // Each new pick is the farthest from those before it, so its distance to them never grows.
  double previous = std::numeric_limits<double>::infinity();
  for (std::size_t m = 1; m < chosen.size(); ++m) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < m; ++j) d = std::min(d, joint_angle_rms_distance(poses.row(chosen[m]).transpose(), poses.row(chosen[j]).transpose()));
    EXPECT_LE(d, previous + 1e-9);
    previous = d;
  }
  EXPECT_EQ(farthest_point_sample(poses, 100).size(), 60u);
}

TEST(FarthestPointSampling, RotationCountsAsThreeAngles) {
  Eigen::VectorXf a = Eigen::VectorXf::Zero(hand::kPoseDofs), b = a;
  b(3) = 0.5f;  // 0.5 rad about x
  EXPECT_NEAR(joint_angle_rms_distance(a, b), std::sqrt(3 * 0.25 / 23), 1e-6);
  b = a, b(hand::kGlobalDofs) = 0.5f;
  EXPECT_NEAR(joint_angle_rms_distance(a, b), std::sqrt(0.25 / 23), 1e-6);
}

TEST(LevenbergMarquardt, SolvesLinearLeastSquares) {
  Eigen::MatrixXd A(5, 2);
  A << 1, 0, 0, 1, 1, 1, 2, -1, 0.5, 3;
  Eigen::VectorXd b(5);
  b << 1, 2, 2.5, 0, 7;
  const ResidualFunction f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J) { r = A * x - b, J = A; };
  const LmResult res = levenberg_marquardt(f, Eigen::VectorXd::Zero(2), 50);
  const Eigen::VectorXd expected = (A.transpose() * A).ldlt().solve(A.transpose() * b);
  EXPECT_TRUE(res.x.isApprox(expected, 1e-6));
  EXPECT_LE(res.final_cost, res.initial_cost);
}

TEST(TinyImage, NormalisationIsMetric) {
  // A flat disc of radius 60 mm facing the camera at 400 mm covers 60 / 240 of the box's side.
  datasets::Frame f;
  f.camera = datasets::icvl_camera();
  f.depth = datasets::DepthImage(f.camera.width_px, f.camera.height_px);
  for (int v = 0; v < f.camera.height_px; ++v)
    for (int u = 0; u < f.camera.width_px; ++u) {
      const Eigen::Vector3d p = f.camera.uvd_to_xyz(Eigen::Vector3d(u + 0.5, v + 0.5, 400));
      if (std::hypot(p.x(), p.y()) <= 60) f.depth.set(u, v, 400);
    }
  const std::vector<std::uint8_t> mask(f.depth.valid_mask().begin(), f.depth.valid_mask().end());
  const std::optional<NormalisedQuery> q = normalise_hand(f, mask, TinyImageSettings{});
  ASSERT_TRUE(q);
  EXPECT_NEAR(q->centre_mm.z(), 400, 1e-6);
  int across = 0;
  for (int i = 0; i < kTinySide; ++i) across += q->tiny[32 * kTinySide + i] != kTinyBackground;
  EXPECT_NEAR(across, 2 * 60.0 / 240 * kTinySide, 2);
  EXPECT_EQ(q->tiny[32 * kTinySide + 32], 127);  // at the centroid's depth: the middle of 0..254
  // Its edges are the rim only (a flat disc has no depth step).
  int edges = 0;
  for (auto e : q->edges) edges += e;
  EXPECT_GT(edges, 40);
  EXPECT_LT(edges, 140);
  // Fewer pixels than min_hand_px: no hand.
  TinyImageSettings strict;
  strict.min_hand_px = 1'000'000;
  EXPECT_FALSE(normalise_hand(f, mask, strict));
}

}  // namespace
}  // namespace hf::retrieval
