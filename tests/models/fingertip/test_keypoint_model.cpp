// The 3D keypoint model and its measurements on synthetic scenes with known answers: the shared
// surface-depth read, the annotation statistics (depth behind the surface, inset from the finger's
// end, silhouette vs depth edge), the evaluation's model ceiling, and the percentiles.
#include "datasets/benchmark_layouts.hpp"

#include "cvar_sized_hand.hpp"
#include "datasets/core/error.hpp"
#include "eval/distribution.hpp"
#include "eval/fingertip_evaluation.hpp"
#include "eval/tip_annotation_stats.hpp"
#include "labeling/fingertip_scenes/synthetic_hand.hpp"
#include "models/fingertip/tip_surface_depth.hpp"

#include <gtest/gtest.h>

namespace hf::fingertip {
namespace {

labeling::SyntheticHandPose open_hand() { return test::cvar_sized_open_hand(); }

// CVAR layout (MSRA order): tips 20 (thumb), 4, 8, 12, 16; each DIP is the joint before.
const std::vector<int> kTips{20, 4, 8, 12, 16};
const std::vector<int> kDips{19, 3, 7, 11, 15};

datasets::Frame frame_of(const labeling::DepthScene& scene) {
  datasets::Frame f;
  f.id = "synthetic/000000";
  f.sequence = "synthetic";
  f.depth = scene.render();
  f.camera = scene.camera();
  f.layout = &datasets::benchmark_joints("cvar").layout;
  f.joints = datasets::JointPositions(21);
  return f;
}

TEST(SurfaceDepth, MedianOfTheUsablePixelsInTheDisc) {
  // Depth = 100 + u + 10 v on a 5x5 patch around (10, 10), pixel (11, 10) unusable.
  auto depth_at = [](int u, int v) { return u == 11 && v == 10 ? 0.0f : static_cast<float>(100 + u + 10 * v); };
  // Radius 1: (10,9) 200, (9,10) 209, (10,10) 210, (10,11) 220 -> upper median 210.
  EXPECT_DOUBLE_EQ(median_surface_depth_mm(10, 10, 1, depth_at), 210.0);
  EXPECT_DOUBLE_EQ(median_surface_depth_mm(10, 10, 0, depth_at), 210.0);
  EXPECT_DOUBLE_EQ(median_surface_depth_mm(11, 10, 0, depth_at), 0.0);  // nothing usable
  // A rim of far pixels around a near centre does not move the median of a mostly near disc.
  auto rim = [](int u, int v) { return std::abs(u - 5) == 2 || std::abs(v - 5) == 2 ? 900.0f : 500.0f; };
  EXPECT_DOUBLE_EQ(median_surface_depth_mm(5, 5, 2, rim), 500.0);
}

TEST(TipAnnotationStats, TipSphereCentreIsOneRadiusBehindTheSurfaceAndInsideTheSilhouette) {
  const datasets::Camera cam = datasets::cvar_camera();
  const labeling::SyntheticHand hand = labeling::make_synthetic_hand(cam, open_hand());
  datasets::Frame f = frame_of(hand.scene);
  // The middle finger points straight up (roll 0): its tip joint at the tip sphere's centre, the
  // DIP 20 mm below it.
  const Eigen::Vector3d tip = hand.extended_tips_mm[2];
  f.joints.set(kTips[2], tip);
  f.joints.set(kDips[2], tip + Eigen::Vector3d(0, 20, 0));
  const HandModelEstimator est{EstimatorSettings{}};
  const auto samples = eval::measure_tip_annotations(f, kTips, kDips, {0, 0, 1, 0, 0}, est, eval::TipAnnotationSettings{});
  ASSERT_EQ(samples.size(), 1u);
  const eval::TipAnnotationSample& k = samples[0];
  EXPECT_EQ(k.finger, 2);
  EXPECT_EQ(k.folder, "synthetic");
  const double radius_mm = 8.5 * 1.25;  // the middle finger capsule of synthetic_hand at scale 1.25
  ASSERT_TRUE(k.has_surface);
  EXPECT_NEAR(k.depth_behind_surface_mm, radius_mm, 1.5);
  ASSERT_TRUE(k.has_inset);
  EXPECT_NEAR(k.inset_mm, radius_mm, 3.0);  // the cap's silhouette is one radius beyond its centre
  EXPECT_FALSE(k.ends_at_depth_edge);       // the finger ends against the empty background
}

TEST(TipAnnotationStats, AFingerInFrontOfThePalmEndsAtADepthEdge) {
  const datasets::Camera cam = datasets::cvar_camera();
  labeling::SyntheticHand hand = labeling::make_synthetic_hand(cam, open_hand());
  // A finger 8 mm in radius over the palm, pointing down towards the wrist inside the palm's
  // silhouette: its base sinks into the palm (so the flood fill reaches it), its end is 20 mm in
  // front of the palm's surface (a depth step, not a silhouette, ends it).
  const Eigen::Vector3d top = hand.palm_center_mm + Eigen::Vector3d(0, -20, -2);
  const Eigen::Vector3d end = hand.palm_center_mm + Eigen::Vector3d(0, 15, -20);
  hand.scene.add_capsule(top, end, 8.0);
  datasets::Frame f = frame_of(hand.scene);
  f.joints.set(kTips[1], end);
  f.joints.set(kDips[1], top);
  const HandModelEstimator est{EstimatorSettings{}};
  const auto samples = eval::measure_tip_annotations(f, kTips, kDips, {0, 1, 0, 0, 0}, est, eval::TipAnnotationSettings{});
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_TRUE(samples[0].has_inset);
  EXPECT_TRUE(samples[0].ends_at_depth_edge);
  EXPECT_NEAR(samples[0].inset_mm, 8.0, 3.0);
  EXPECT_NEAR(samples[0].depth_behind_surface_mm, 8.0, 1.5);
  // Invisible tips give no sample; bad joint lists are errors.
  EXPECT_TRUE(eval::measure_tip_annotations(f, kTips, kDips, {0, 0, 0, 0, 0}, est, eval::TipAnnotationSettings{}).empty());
  const std::vector<int> two_tips{20, 4};
  EXPECT_THROW(eval::measure_tip_annotations(f, two_tips, kDips, {0, 1, 0, 0, 0}, est, eval::TipAnnotationSettings{}), core::Error);
}

// One synthetic frame as a FrameSource.
class OneFrame : public datasets::FrameSource {
 public:
  explicit OneFrame(datasets::Frame f) : frame_(std::move(f)) {}
  std::size_t size() const override { return 1; }
  datasets::Frame load(std::size_t) const override { return frame_; }
  const datasets::JointLayout& layout() const override { return *frame_.layout; }
  datasets::Camera camera() const override { return frame_.camera; }
  std::string name() const override { return "synthetic"; }

 private:
  datasets::Frame frame_;
};

TEST(FingertipEvaluation, CeilingUsesTheKeypointModelsFingerRadius) {
  const datasets::Camera cam = datasets::cvar_camera();
  const labeling::SyntheticHand hand = labeling::make_synthetic_hand(cam, open_hand());
  datasets::Frame f = frame_of(hand.scene);
  // Annotations 8 mm further back along the ray than the tip spheres' centres: ~18.6 mm behind
  // the visible surface, so the bare surface is more than 15 mm off, the surface plus a 10 mm
  // finger radius ~8.6 mm.
  for (int t = 0; t < 5; ++t) {
    const Eigen::Vector3d c = hand.extended_tips_mm[t];
    f.joints.set(kTips[t], c + c.normalized() * 8.0);
  }
  const OneFrame source(f);
  const eval::FingertipFlags all{1, 1, 1, 1, 1};
  EstimatorSettings s;
  s.fingertips.finger_radius_mm = 10;
  const auto r = eval::evaluate_fingertips(source, kTips, [&](std::size_t, const datasets::Frame&) { return &all; },
                                     HandModelEstimator(s), false);
  ASSERT_EQ(r.folders.size(), 1u);
  const auto& a = r.folders[0];
  EXPECT_EQ(a.visible_tips, 5u);
  EXPECT_EQ(a.visible_tips_depth_agrees, 5u);
  EXPECT_EQ(a.visible_tips_surface_agrees, 0u);
  // Every tip has a detection on its ray; its depth error is the 8 mm the annotation was moved
  // back minus the residual of the model (the read disc sits on the sphere, not its front point).
  ASSERT_EQ(a.on_ray_depth_error_mm.size(), 5u);
  for (double dz : a.on_ray_depth_error_mm) EXPECT_LT(std::abs(dz), 12.0);
  std::size_t missed = 0;
  for (const auto& [stage, n] : a.missed_by_stage) missed += n;
  EXPECT_EQ(missed, a.visible_tips - a.correct_tips);
}

TEST(Distribution, PercentilesInterpolateBetweenClosestRanks) {
  std::vector<double> v;
  for (int i = 100; i >= 0; --i) v.push_back(i);  // 0..100, unsorted
  const eval::Distribution d = eval::Distribution::of(v);
  EXPECT_EQ(d.count, 101u);
  EXPECT_DOUBLE_EQ(d.p10, 10);
  EXPECT_DOUBLE_EQ(d.p25, 25);
  EXPECT_DOUBLE_EQ(d.p50, 50);
  EXPECT_DOUBLE_EQ(d.p90, 90);
  EXPECT_DOUBLE_EQ(d.mean, 50);
  EXPECT_EQ(eval::Distribution::of({}).count, 0u);
  EXPECT_EQ(eval::Distribution::of({}).to_json()["count"], 0);
}

}  // namespace
}  // namespace hf::fingertip
