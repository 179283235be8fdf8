// Choosing the hand among blobs (stage 3d), the held-object scenes, class balance and the
// image-plane reading of the fingertip metric.
#include "models/fingertip/hand_choice.hpp"

#include "cvar_sized_hand.hpp"
#include "datasets/core/error.hpp"
#include "eval/fingertip_accuracy.hpp"
#include "labeling/fingertip_scenes/synthetic_hand.hpp"
#include "models/fingertip/hand_model_estimator.hpp"
#include "train/blob_training_set.hpp"

#include <fstream>
#include <set>
#include <gtest/gtest.h>

namespace hf::fingertip {
namespace {

BlobChoiceRecord record(double confidence, double depth_mm, double radius_mm, double width_mm, Eigen::Vector3d palm_mm,
                        int pixels) {
  BlobChoiceRecord r;
  r.confidence = confidence;
  r.median_depth_mm = depth_mm;
  r.palm_radius_mm = radius_mm;
  r.base_width_mm = width_mm;
  r.palm_center_mm = palm_mm;
  r.pixel_count = pixels;
  return r;
}

TEST(HandChoice, CuesGateTheBlobsAndNoCandidateIsNoHand) {
  ChoiceSettings s;  // tighter than the CVAR defaults, to test every gate
  s.max_palm_radius_mm = 70;
  s.min_base_width_mm = 30;
  s.max_base_width_mm = 160;
  std::vector<BlobChoiceRecord> blobs{record(1, 500, 90, 80, {0, 0, 500}, 5000),   // palm circle too large (a desk piece)
                                      record(1, 500, 40, 300, {0, 0, 500}, 5000),  // base far wider than a forearm
                                      record(1, 500, 40, 10, {0, 0, 500}, 5000)};  // a stick
  EXPECT_EQ(choose_hand(blobs, s, 0.5, false, std::nullopt), -1);
  EXPECT_FALSE(blobs[0].palm_in_range);
  EXPECT_FALSE(blobs[1].base_forearm_wide);
  EXPECT_FALSE(blobs[2].base_forearm_wide);
  ChoiceSettings off = s;
  off.use_cues = false;
  EXPECT_GE(choose_hand(blobs, off, 0.5, false, std::nullopt), 0);
}

TEST(HandChoice, ClassifierThresholdNearnessAndPriorRankTheCandidates) {
  const ChoiceSettings s;
  // Below the threshold: never chosen, however near.
  std::vector<BlobChoiceRecord> a{record(0.4, 400, 40, 80, {0, 0, 400}, 9000), record(0.6, 600, 40, 80, {100, 0, 600}, 3000)};
  EXPECT_EQ(choose_hand(a, s, 0.5, true, std::nullopt), 1);
  // Equal confidence: the nearer wins by nearness_weight per 100 mm.
  std::vector<BlobChoiceRecord> b{record(0.8, 600, 40, 80, {100, 0, 600}, 9000), record(0.8, 450, 40, 80, {0, 0, 450}, 3000)};
  EXPECT_EQ(choose_hand(b, s, 0.5, true, std::nullopt), 1);
  EXPECT_NEAR(b[0].score, 0.8 - s.nearness_weight * 1.5, 1e-12);
  // The previous frame's hand outweighs a 100 mm depth difference.
  EXPECT_EQ(choose_hand(b, s, 0.5, true, Eigen::Vector3d(110, 5, 590)), 0);
  EXPECT_TRUE(b[0].near_previous_hand);
  EXPECT_FALSE(b[1].near_previous_hand);
  // Where the previous hand was, the classifier's bar is lowered by prior_weight (hysteresis).
  std::vector<BlobChoiceRecord> c{record(0.35, 500, 40, 80, {0, 0, 500}, 5000)};
  EXPECT_EQ(choose_hand(c, s, 0.5, true, std::nullopt), -1);
  EXPECT_EQ(choose_hand(c, s, 0.5, true, Eigen::Vector3d(10, 0, 500)), 0);
  EXPECT_EQ(choose_hand(c, s, 0.5, true, Eigen::Vector3d(300, 0, 500)), -1);  // outside the gate
  // Without a classifier and without the weights, the larger blob wins (the stage-2 rule of before).
  ChoiceSettings flat = s;
  flat.nearness_weight = 0;
  flat.prior_weight = 0;
  EXPECT_EQ(choose_hand(b, flat, 0.5, false, Eigen::Vector3d(0, 0, 450)), 0);
}

TEST(HandChoice, BaseWidthOfAForearmLeavingTheBottomEdgeIsItsDiameter) {
  const datasets::Camera cam = datasets::cvar_camera();
  labeling::DepthScene scene(cam);
  scene.add_capsule({0, -20, 480}, {0, 400, 480}, 30);  // upright, 60 mm wide, through the bottom edge
  PixelCloud cloud(scene.render(), cam);
  const BlobSearchResult blobs = find_hand_blobs(cloud, cam, BlobSettings{});
  ASSERT_EQ(blobs.kept.size(), 1u);
  // The base band of a cut blob is the pixels geodesically nearest the cut (a curved band), so the
  // width is within the diameter and more than half of it.
  EXPECT_GT(base_width_mm(blobs.kept[0], cloud), 30.0);
  EXPECT_LE(base_width_mm(blobs.kept[0], cloud), 62.0);
  EXPECT_NEAR(median_blob_depth_mm(blobs.kept[0], cloud), 480.0 - 30 * 0.6, 12.0);  // a cylinder's front
}

// A small classifier trained on synthetic blobs only (hands, distractors and held objects).
BlobClassifier small_classifier() {
  const HandModelEstimator est{EstimatorSettings{}};
  std::vector<LabelledFeature> samples;
  train::add_synthetic_blobs(datasets::cvar_camera(), 40, 40, 21, est, samples);
  train::add_held_object_blobs(datasets::cvar_camera(), 60, 21, est, samples);
  train::balance_classes(samples);
  return BlobClassifier::train(samples, SvrParameters{}, 48, 7.5, core::Provenance{"test", "", "", 21, {}});
}

// The user's open hand on the left and an object on the right, both through the bottom edge.
labeling::DepthScene object_scene(bool with_hand, int object) {
  labeling::DepthScene scene(datasets::cvar_camera());
  if (object == 0)  // a can
    for (double dx = -12; dx <= 12; dx += 6) scene.add_capsule({130 + dx, 20, 520}, {130 + dx, 400, 520}, 16);
  else  // a phone held on edge
    scene.add_box({100, -40, 480}, {160, 400, 490});
  if (!with_hand) return scene;
  labeling::SyntheticHandPose pose = test::cvar_sized_open_hand();
  pose.palm_center_mm = {-60, -30, 470};
  return labeling::add_synthetic_hand(scene, pose).scene;
}

TEST(HandChoice, HandAndObjectOnTheBottomEdgeFindsTheHandAndTheObjectAloneIsNoHand) {
  const HandModelEstimator est(EstimatorSettings{}, small_classifier());
  const datasets::Camera cam = datasets::cvar_camera();
  for (int object = 0; object < 2; ++object) {
    const HandModel both = est.estimate(object_scene(true, object).render(), cam);
    EXPECT_GE(both.report.blobs_in_area_window, 2) << object;  // the object is a blob of its own
    ASSERT_TRUE(both.found) << object;
    EXPECT_LT(both.palm_center.xyz_mm.x(), 0.0) << object;     // the hand's side, not the object's
    EXPECT_GE(both.detected_fingertips, 4) << object;
    const HandModel alone = est.estimate(object_scene(false, object).render(), cam);
    ASSERT_GE(alone.report.blobs_in_area_window, 1) << object;
    EXPECT_FALSE(alone.found) << object;
    EXPECT_EQ(alone.report.chosen_blob, -1);
  }
}

TEST(HeldObjectScenes, SameStreamSameSceneAndEveryKindAppears) {
  const datasets::Camera cam = datasets::cvar_camera();
  std::set<std::string> kinds;
  for (std::uint64_t i = 0; i < 24; ++i) {
    core::FrameRandomStream a(4, i), b(4, i);
    const labeling::HeldObjectScene x = labeling::make_held_object_scene(cam, a, i % 2 == 1);
    const labeling::HeldObjectScene y = labeling::make_held_object_scene(cam, b, i % 2 == 1);
    EXPECT_EQ(x.object_kind, y.object_kind);
    EXPECT_EQ(x.has_hand, i % 2 == 1);
    const datasets::DepthImage dx = x.scene.render(), dy = y.scene.render();
    int bottom_valid = 0;
    for (int u = 0; u < cam.width_px; ++u) {
      ASSERT_EQ(dx.depth_mm(u, cam.height_px - 1), dy.depth_mm(u, cam.height_px - 1));
      bottom_valid += dx.valid(u, cam.height_px - 1);
    }
    EXPECT_GT(bottom_valid, 10) << x.object_kind;  // the object reaches the bottom edge
    kinds.insert(x.object_kind);
  }
  EXPECT_EQ(kinds.size(), labeling::held_object_kinds().size());
}

TEST(BlobTrainingSet, BalanceRepeatsTheSmallerClassInOrder) {
  std::vector<LabelledFeature> s{{{1.f}, true}, {{2.f}, false}, {{3.f}, false}, {{4.f}, false}, {{5.f}, false}, {{6.f}, true}};
  EXPECT_EQ(train::balance_classes(s), 2u);
  ASSERT_EQ(s.size(), 8u);
  EXPECT_TRUE(s[6].is_hand);
  EXPECT_EQ(s[6].feature[0], 1.f);
  EXPECT_EQ(s[7].feature[0], 6.f);
  std::vector<LabelledFeature> one{{{1.f}, true}};
  EXPECT_EQ(train::balance_classes(one), 0u);  // one class only: nothing to balance against
}

TEST(FingertipMetric, ImagePlaneDistanceIgnoresTheDepthAlongTheRay) {
  const Eigen::Vector3d truth(20, -10, 500);
  EXPECT_NEAR(eval::image_plane_distance_mm(truth * (540.0 / 500.0), truth), 0.0, 1e-9);  // 40 mm behind, same ray
  EXPECT_NEAR(eval::image_plane_distance_mm(Eigen::Vector3d(32, -10, 500), truth), 12.0, 1e-9);
  EXPECT_NEAR(eval::image_plane_distance_mm(Eigen::Vector3d(40, -20, 1000), truth), 0.0, 1e-9);
  EXPECT_TRUE(std::isinf(eval::image_plane_distance_mm(Eigen::Vector3d(0, 0, 0), truth)));
  // A depth error alone misses in 3D and is correct in the image plane.
  const std::vector<Eigen::Vector3d> gt{truth}, pred{truth * 1.08};
  const std::vector<std::uint8_t> vis{1};
  EXPECT_EQ(eval::match_fingertips(gt, vis, pred, 15, eval::FingertipMatching::kHungarian).correct, 0);
  EXPECT_EQ(eval::match_fingertips_image_plane(gt, vis, pred, 15, eval::FingertipMatching::kHungarian).correct, 1);
}

TEST(ChoiceSettings, TomlTableRoundTripsAndRangesAreChecked) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "hf_choice_settings.toml";
  {
    std::ofstream f(p);
    f << "[choice]\nprior_weight = 0.5\nmin_palm_radius_mm = 25.0\nuse_cues = false\n";
  }
  const EstimatorSettings s = EstimatorSettings::from_toml_file(p);
  EXPECT_DOUBLE_EQ(s.choice.prior_weight, 0.5);
  EXPECT_DOUBLE_EQ(s.choice.min_palm_radius_mm, 25.0);
  EXPECT_FALSE(s.choice.use_cues);
  EXPECT_EQ(EstimatorSettings::from_json(s.to_json(), "json").to_json(), s.to_json());
  {
    std::ofstream f(p);
    f << "[choice]\nmin_palm_radius_mm = 120.0\n";
  }
  EXPECT_THROW(EstimatorSettings::from_toml_file(p), core::Error);  // above max_palm_radius_mm
  {
    std::ofstream f(p);
    f << "[choice]\nnearness_weight = 11.0\n";
  }
  EXPECT_THROW(EstimatorSettings::from_toml_file(p), core::Error);
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace hf::fingertip
