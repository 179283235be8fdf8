// Fingertip detection accuracy (visible tips within 15 mm, one-to-one) and the visibility files.
#include "datasets/core/error.hpp"

#include "eval/fingertip_accuracy.hpp"
#include "eval/fingertip_visibility.hpp"
#include "eval/hungarian_assignment.hpp"
#include "tests/datasets/error_of.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>

namespace hf::eval {
namespace {

namespace fs = std::filesystem;
using V = Eigen::Vector3d;
const double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(HungarianAssignment, FindsTheMinimumCostAssignment) {
  Eigen::MatrixXd c(3, 3);
  c << 4, 1, 3,
       2, 0, 5,
       3, 2, 2;
  const std::vector<int> a = hungarian_assignment(c);  // optimum 1 + 2 + 2 = 5: (0,1), (1,0), (2,2)
  EXPECT_EQ(a, (std::vector<int>{1, 0, 2}));
  Eigen::MatrixXd wide(1, 3);
  wide << 5, 1, 3;
  EXPECT_EQ(hungarian_assignment(wide), std::vector<int>{1});
  EXPECT_THROW(hungarian_assignment(Eigen::MatrixXd::Zero(3, 2)), core::Error);
}

TEST(FingertipAccuracy, ByIndexCountsVisibleTipsWithinRadius) {
  const std::vector<V> gt = {V(0, 0, 500), V(20, 0, 500), V(40, 0, 500), V(60, 0, 500), V(80, 0, 500)};
  const std::vector<V> pred = {V(0, 0, 514), V(20, 16, 500), V(40, 0, 500), V(kNan, 0, 0), V(80, 9, 512)};
  // tip 0: 14 mm ok; tip 1: 16 mm too far; tip 2: 0 mm but invisible; tip 3 missing; tip 4: 15 mm ok (<=).
  const FingertipMatch m = match_fingertips(gt, {1, 1, 0, 1, 1}, pred, 15.0, FingertipMatching::kByIndex);
  EXPECT_EQ(m.visible, 4);
  EXPECT_EQ(m.correct, 2);
  EXPECT_EQ(m.matched_prediction, (std::vector<int>{0, -1, -1, -1, 4}));
  FingertipAccuracy acc;
  acc.add(m);
  acc.add(m);
  EXPECT_DOUBLE_EQ(acc.accuracy(), 0.5);
}

TEST(FingertipAccuracy, HungarianBeatsGreedyNearestFirst) {
  const std::vector<V> gt = {V(0, 0, 0), V(20, 0, 0)};
  const std::vector<V> pred = {V(12, 0, 0), V(33, 0, 0)};
  // Greedy nearest-first: p0-B (8 mm), then A's only candidate p1 is 33 mm away: 1 correct.
  // Optimum: p0-A (12 mm) and p1-B (13 mm): 2 correct.
  const FingertipMatch m = match_fingertips(gt, {1, 1}, pred, 15.0, FingertipMatching::kHungarian);
  EXPECT_EQ(m.correct, 2);
  EXPECT_EQ(m.matched_prediction, (std::vector<int>{0, 1}));
}

TEST(FingertipAccuracy, HungarianWithFewerPredictionsThanTipsAndInvisibleTips) {
  const std::vector<V> gt = {V(0, 0, 0), V(100, 0, 0), V(200, 0, 0)};
  const std::vector<V> pred = {V(101, 0, 0)};
  const FingertipMatch m = match_fingertips(gt, {1, 0, 1}, pred, 15.0, FingertipMatching::kHungarian);
  EXPECT_EQ(m.visible, 2);
  EXPECT_EQ(m.correct, 0);  // the only close tip is invisible and cannot claim the prediction
  const FingertipMatch all = match_fingertips(gt, {1, 1, 1}, pred, 15.0, FingertipMatching::kHungarian);
  EXPECT_EQ(all.correct, 1);
  EXPECT_EQ(all.matched_prediction, (std::vector<int>{-1, 0, -1}));
}

TEST(FingertipAccuracy, ByIndexNeedsOnePredictionPerTip) {
  EXPECT_THROW(match_fingertips({V(0, 0, 0)}, {1}, {}, 15.0, FingertipMatching::kByIndex), core::Error);
}

TEST(FingertipVisibility, ReadsFlagsThumbFirstAndRejectsBadLines) {
  const fs::path dir = fs::temp_directory_path() / "hf_eval_vis" / "P9";
  fs::create_directories(dir);
  std::ofstream(dir / "visible_fingertips.txt") << "000000_depth.png 1 0 1 1 0 \n000001_depth.png 1 1 1 1 1\n";
  FingertipVisibility v;
  read_fingertip_visibility(dir / "visible_fingertips.txt", v);
  const FingertipFlags* f = v.find("./CVAR/P9/000000_depth.png");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(*f, (FingertipFlags{0, 1, 1, 0, 1}));  // file order pinky..thumb reversed
  EXPECT_EQ(v.find("./CVAR/P1/000000_depth.png"), nullptr);
  std::ofstream(dir / "bad.txt") << "000000_depth.png 1 0 2 1 0\n";
  try {
    read_fingertip_visibility(dir / "bad.txt", v);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:1:"), std::string::npos) << e.what();
  }
}

TEST(FingertipVisibility, FrameListedTwiceAndNameOfAnotherFolderAreErrors) {
  const fs::path dir = fs::temp_directory_path() / "hf_eval_vis" / "P8";
  fs::create_directories(dir);
  std::ofstream(dir / "twice.txt") << "000000_depth.png 1 1 1 1 1\n./CVAR/P8/000000_depth.png 0 0 0 0 0\n";
  FingertipVisibility v;
  EXPECT_EQ(datasets::test::error_of([&] { read_fingertip_visibility(dir / "twice.txt", v); }),
            (dir / "twice.txt").string() + ":2: frame P8/000000 is listed twice");
  std::ofstream(dir / "foreign.txt") << "./CVAR/P1/000001_depth.png 1 1 1 1 1\n";
  EXPECT_EQ(datasets::test::error_of([&] { read_fingertip_visibility(dir / "foreign.txt", v); }),
            (dir / "foreign.txt").string() + ":1: frame './CVAR/P1/000001_depth.png' belongs to folder 'P1', not 'P8'");
}

TEST(FingertipVisibility, RealCvarFolder) {
  const fs::path p = fs::path(HANDFORGE_SHARED_DATA) / "cvar" / "P3" / "visible_fingertips.txt";
  if (!fs::exists(p)) GTEST_SKIP() << "no shared CVAR data";
  FingertipVisibility v;
  read_fingertip_visibility(p, v);
  EXPECT_EQ(v.frames.size(), 348u);
  const FingertipFlags* f = v.find("./CVAR/P3/000008_depth.png");  // "1 0 1 1 1": the ring tip hidden
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(*f, (FingertipFlags{1, 1, 1, 0, 1}));
}

}  // namespace
}  // namespace hf::eval
