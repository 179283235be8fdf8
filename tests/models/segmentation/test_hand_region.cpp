// Hand segmentation without ground truth: scenes whose right answer is known by construction.
#include "models/segmentation/hand_region.hpp"

#include "datasets/core/error.hpp"

#include <gtest/gtest.h>

namespace hf::segmentation {
namespace {

// A 320 x 240 ICVL-camera frame: a wall at 900 mm, a "hand" rectangle at 400 mm (rows 60..239 of
// columns 120..179, touching the bottom edge), a nearer 2 x 2 speck of flying pixels at 300 mm, and
// a "cup" at 380 mm (rows 150..199, columns 250..289) that touches neither the hand nor the bottom.
datasets::Frame scene() {
  datasets::Frame f;
  f.camera = datasets::icvl_camera();
  f.depth = datasets::DepthImage(320, 240);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) f.depth.set(u, v, 900.0f);
  for (int v = 60; v < 240; ++v)
    for (int u = 120; u < 180; ++u) f.depth.set(u, v, 400.0f + 0.2f * static_cast<float>(v - 60));
  for (int v = 10; v < 12; ++v)
    for (int u = 20; u < 22; ++u) f.depth.set(u, v, 300.0f);
  for (int v = 150; v < 200; ++v)
    for (int u = 250; u < 290; ++u) f.depth.set(u, v, 380.0f);
  return f;
}

bool in_hand(int u, int v) { return u >= 120 && u < 180 && v >= 60; }
bool in_cup(int u, int v) { return u >= 250 && u < 290 && v >= 150 && v < 200; }

std::vector<std::uint8_t> truth(bool (*inside)(int, int)) {
  std::vector<std::uint8_t> m(320 * 240, 0);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) m[v * 320 + u] = inside(u, v);
  return m;
}

TEST(HandRegion, NearestComponentSkipsSpecksAndTakesTheNearestSurface) {
  HandRegionSettings s;
  s.strategy = HandRegionStrategy::kNearestComponent;
  s.radius_mm = 2000;
  const auto mask = hand_region(scene(), s);
  // The cup (380 mm) is nearer than the hand (400 mm): the nearest surface is the cup, not the speck.
  const RegionScore cup = score_region(mask, truth(in_cup));
  EXPECT_EQ(cup.recall(), 1.0);
  EXPECT_EQ(cup.precision(), 1.0);
}

TEST(HandRegion, BottomEdgeTakesTheArmFromTheBottomNotTheNearerObject) {
  HandRegionSettings s;
  s.strategy = HandRegionStrategy::kBottomEdge;
  s.radius_mm = 2000;
  const RegionScore hand = score_region(hand_region(scene(), s), truth(in_hand));
  EXPECT_EQ(hand.recall(), 1.0);
  EXPECT_EQ(hand.precision(), 1.0);  // the wall touches the bottom too, but lies deeper
}

TEST(HandRegion, BottomEdgeCutsAtTheRadiusFromTheFarEnd) {
  HandRegionSettings s;
  s.strategy = HandRegionStrategy::kBottomEdge;
  s.radius_mm = 80;
  const auto mask = hand_region(scene(), s);
  // The far end is the hand's top row (v = 60); 80 mm at 400 mm depth is about 48 px of ICVL's
  // fx 241: the top rows are kept, the bottom rows are not.
  EXPECT_EQ(mask[60 * 320 + 150], 1);
  EXPECT_EQ(mask[239 * 320 + 150], 0);
  const RegionScore hand = score_region(mask, truth(in_hand));
  EXPECT_EQ(hand.precision(), 1.0);
  EXPECT_LT(hand.recall(), 0.5);
}

TEST(HandRegion, JointRadiusAroundTheAnnotatedCentre) {
  datasets::Frame f = scene();
  f.joints = datasets::JointPositions(1);
  f.joints.set(0, f.camera.uvd_to_xyz(Eigen::Vector3d(270, 175, 380)));
  HandRegionSettings s;
  s.strategy = HandRegionStrategy::kJointRadius;
  s.radius_mm = 60;
  const RegionScore cup = score_region(hand_region(f, s), truth(in_cup));
  EXPECT_EQ(cup.precision(), 1.0);
  EXPECT_EQ(cup.recall(), 1.0);
  f.joints = datasets::JointPositions(1);  // no valid joint: nothing is hand
  const auto none = hand_region(f, s);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
}

TEST(HandRegion, AllValidIsTheValidMask) {
  datasets::Frame f = scene();
  f.depth.invalidate(3, 4);
  const auto mask = hand_region(f, HandRegionSettings{});
  EXPECT_EQ(mask[4 * 320 + 3], 0);
  EXPECT_EQ(std::count(mask.begin(), mask.end(), 1), 320 * 240 - 1);
}

TEST(HandRegion, NamesAndRangesAreChecked) {
  for (const std::string& n : hand_region_strategy_names()) EXPECT_EQ(to_string(hand_region_strategy(n)), n);
  EXPECT_THROW(hand_region_strategy("nearest"), core::Error);
  HandRegionSettings s;
  s.depth_step_mm = -1;
  try {
    s.check("--segmentation");
    ADD_FAILURE() << "a negative depth step";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("depth_step_mm"), std::string::npos) << e.what();
  }
  s = HandRegionSettings{};
  s.radius_mm = std::nan("");
  EXPECT_THROW(s.check("x"), core::Error);
}

}  // namespace
}  // namespace hf::segmentation
