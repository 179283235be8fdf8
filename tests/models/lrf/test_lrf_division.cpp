// Division semantics on hand-made trees: a division node sends the search down both children with its
// stored offsets (Algorithm 2), leaves vote for their joints, the votes meet at the mode nearest the
// dependent vertex, and the error regressor's layers graft below division nodes without disturbing the
// others.
#include "datasets/core/error.hpp"
#include "models/lrf/division_graft.hpp"
#include "models/lrf/lrf_prediction.hpp"
#include "tiny_lrf.hpp"

#include <gtest/gtest.h>

namespace hf::lrf {
namespace {

constexpr std::array<float, 6> kRoot = {10, -20, 5, -30, 40, 15};
constexpr std::array<float, 6> kLatent = {-7, 3, 2, 12, -9, -4};

TEST(LrfDivision, EveryDivisionNodeSendsTheSearchDownBothChildren) {
  const LrfForest f = testing::constant_lrf(1, kRoot, kLatent);
  ASSERT_EQ(f.stage_vertices(), (std::vector<int>{0, 2}));
  const datasets::Frame frame = testing::flat_frame(400);
  const LrfPrediction p = predict_lrf(f, frame);
  ASSERT_TRUE(p.centroid.valid);
  EXPECT_NEAR(p.centroid.xyz_mm.z(), 400.0, 1e-6);
  const Eigen::Vector3d rho0 = p.centroid.xyz_mm;
  const Eigen::Vector3d latent = rho0 + Eigen::Vector3d(kRoot[3], kRoot[4], kRoot[5]);
  const Eigen::Vector3d expected[3] = {rho0 + Eigen::Vector3d(kRoot[0], kRoot[1], kRoot[2]),
                                       latent + Eigen::Vector3d(kLatent[0], kLatent[1], kLatent[2]),
                                       latent + Eigen::Vector3d(kLatent[3], kLatent[4], kLatent[5])};
  ASSERT_EQ(p.joints.valid_count(), 3);
  for (int j = 0; j < 3; ++j) EXPECT_LT((p.joints.xyz_mm.col(j) - expected[j]).norm(), 1e-4) << "joint " << j;
}

TEST(LrfDivision, TheTreesVotesMeetByMeanShift) {
  // Tree t shifts every offset by t mm: joint 0's votes lie on a line 1·(1,1,1) mm apart, the deeper
  // joints' 2·(1,1,1) apart (two offsets), symmetric about tree 1's; the mode is the middle vote.
  const LrfForest one = testing::constant_lrf(1, kRoot, kLatent, 0);
  const LrfForest three = testing::constant_lrf(3, kRoot, kLatent, 1);
  const datasets::Frame frame = testing::flat_frame(400);
  const LrfPrediction p1 = predict_lrf(one, frame), p3 = predict_lrf(three, frame);
  EXPECT_LT((p3.joints.xyz_mm.col(0) - (p1.joints.xyz_mm.col(0) + Eigen::Vector3d(1, 1, 1))).norm(), 0.05);
  for (int j = 1; j < 3; ++j) EXPECT_LT((p3.joints.xyz_mm.col(j) - (p1.joints.xyz_mm.col(j) + Eigen::Vector3d(2, 2, 2))).norm(), 0.05);
}

TEST(LrfDivision, EachJointTakesTheModeNearestItsDependentVertex) {
  std::vector<Eigen::Vector3d> votes;
  for (int k = 0; k < 5; ++k) votes.push_back(Eigen::Vector3d(0.5 * k - 1, 0, 0));   // mode A at 0
  for (int k = 0; k < 3; ++k) votes.push_back(Eigen::Vector3d(100 + 0.5 * k - 0.5, 0, 0));  // mode B at 100
  EXPECT_NEAR(mode_nearest(votes, Eigen::Vector3d(90, 0, 0), 5).x(), 100.0, 0.05);
  EXPECT_NEAR(mode_nearest(votes, Eigen::Vector3d(-5, 0, 0), 5).x(), 0.0, 0.05);
  const std::vector<Eigen::Vector3d> none;
  EXPECT_THROW(mode_nearest(none, Eigen::Vector3d::Zero(), 5), core::Error);
}

forest::DepthDifferenceFeature feature_id(float id) { return {id, 0, 0, 0}; }

// A stage of two split nodes and three division nodes: root (feature 0) → [division 0 | node 1];
// node 1 (feature 1) → [division 1 | division 2]. Division l holds offsets l, l, l, l, l, l.
LrfStage three_division_stage() {
  LrfStage st;
  const auto r = st.table.add_split(feature_id(0), 0.5f);
  const auto n1 = st.table.add_split(feature_id(1), 0.5f);
  st.table.root = r;
  st.table.set_child(r, true, forest::leaf_ref(0));
  st.table.set_child(r, false, n1);
  st.table.set_child(n1, true, forest::leaf_ref(1));
  st.table.set_child(n1, false, forest::leaf_ref(2));
  st.table.leaf_count = 3;
  for (int l = 0; l < 3; ++l) st.division_mm.insert(st.division_mm.end(), 6, static_cast<float>(l));
  return st;
}

// The division reached when feature k's response is bits[k] (0 or 1).
float reached(const LrfStage& st, std::array<int, 4> bits) {
  const std::int32_t l = st.table.find_leaf([&](const forest::DepthDifferenceFeature& f) { return static_cast<float>(bits[static_cast<int>(f.u_dx_px_m)]); });
  return st.division(l)[0];
}

TEST(LrfDivision, ErrorLayersGraftBelowTheirDivisionNodeOnly) {
  LrfStage st = three_division_stage();
  DivisionGraft g;
  g.division = 1;
  const auto gr = g.layers.add_split(feature_id(2), 0.5f);
  g.layers.root = gr;
  g.layers.set_child(gr, true, forest::leaf_ref(0));
  g.layers.set_child(gr, false, forest::leaf_ref(1));
  g.layers.leaf_count = 2;
  g.division_mm.insert(g.division_mm.end(), 6, 10.0f);
  g.division_mm.insert(g.division_mm.end(), 6, 11.0f);
  graft_divisions(st, {g});
  EXPECT_EQ(st.table.leaf_count, 4);
  EXPECT_EQ(st.table.split_count(), 3u);
  EXPECT_EQ(st.error_split_nodes, 1);
  ASSERT_EQ(st.division_mm.size(), 24u);
  // The untouched divisions keep their offsets, the grafted one gives way to its layers'.
  EXPECT_EQ(reached(st, {0, 0, 0, 0}), 0.0f);
  EXPECT_EQ(reached(st, {1, 0, 0, 0}), 10.0f);
  EXPECT_EQ(reached(st, {1, 0, 1, 0}), 11.0f);
  EXPECT_EQ(reached(st, {1, 1, 0, 0}), 2.0f);
  // Every child reference still points forward.
  for (std::size_t i = 0; i < st.table.split_count(); ++i)
    for (auto c : st.table.nodes[i].child) EXPECT_TRUE(forest::is_leaf(c) || c > static_cast<forest::NodeRef>(i));
}

TEST(LrfDivision, AGraftWithoutSplitsCorrectsItsDivisionInPlace) {
  LrfStage st = three_division_stage();
  DivisionGraft g;
  g.division = 0;
  g.layers.root = forest::leaf_ref(0);
  g.layers.leaf_count = 1;
  g.division_mm.assign(6, -3.0f);
  graft_divisions(st, {g});
  EXPECT_EQ(st.table.leaf_count, 3);
  EXPECT_EQ(st.error_split_nodes, 0);
  EXPECT_EQ(reached(st, {0, 0, 0, 0}), -3.0f);
  EXPECT_EQ(reached(st, {1, 1, 0, 0}), 2.0f);
}

TEST(LrfDivision, GraftsNamingNoDivisionNodeAreRefused) {
  LrfStage st = three_division_stage();
  DivisionGraft g;
  g.division = 3;
  g.layers.root = forest::leaf_ref(0);
  g.layers.leaf_count = 1;
  g.division_mm.assign(6, 0.0f);
  EXPECT_THROW(graft_divisions(st, {g}), core::Error);
  g.division = 0;
  g.division_mm.assign(5, 0.0f);
  EXPECT_THROW(graft_divisions(st, {g}), core::Error);
}

}  // namespace
}  // namespace hf::lrf
