#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/error.hpp"
#include "labeling/bone_segments.hpp"
#include "labeling/hand_gestures.hpp"
#include "labeling/hand_placement.hpp"
#include "labeling/nearest_bone_labeler.hpp"
#include "labeling/part_labeler.hpp"
#include "labeling/relabel.hpp"
#include "labeling/synthetic_frames.hpp"
#include "labeling_fixture.hpp"
#include "models/hand/hand_ik.hpp"

#include <gtest/gtest.h>

namespace hf::labeling {
namespace {

int digit_of(std::uint8_t part) { return part >= 1 && part <= 15 ? (part - 1) / 3 : -1; }

// A fist seen palm-on: the thumb and the curled fingers lie in front of each other.
TEST(PartLabeler, FrontFingerTakesThePixelUnlikeTheNearestBoneLabeller) {
  const datasets::Camera cam = datasets::icvl_camera();
  const auto& k = *test::right_hand();
  HandRenderer r(test::right_hand());
  hand::HandPose p = k.rest_pose();
  apply_hand_shape(k, gesture_shape("fist"), p);
  place_hand(k, facing_camera_rotation(k, cam), {0, 0, 300}, p);
  r.set_pose(p);
  const RenderedFrame truth = r.render(cam);
  const LabelResult rays = label_by_ray_casting(r, truth.depth, cam);
  std::vector<std::uint8_t> mask(truth.parts.labels.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = truth.parts.labels[i] < datasets::kHandPartCount;
  const datasets::PartLabelImage nearest = label_by_nearest_bone(bone_segments(r.rig(), r.joint_transforms()), truth.depth, cam, mask);
  std::size_t hand = 0, ray_ok = 0, nearest_hidden_digit = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) continue;
    ++hand;
    ray_ok += rays.parts.labels[i] == truth.parts.labels[i];
    const int visible = digit_of(truth.parts.labels[i]), near = digit_of(nearest.labels[i]);
    nearest_hidden_digit += visible >= 0 && near >= 0 && visible != near;
  }
  ASSERT_GT(hand, 3000u);
  EXPECT_EQ(ray_ok, hand);  // every pixel takes the part of the surface the camera sees
  EXPECT_GE(rays.stats.agree, hand);  // plus the forearm's pixels
  // The nearest-bone labeller gives hundreds of visible finger pixels to a digit behind them.
  EXPECT_GT(nearest_hidden_digit, 150u);
  const LabelAgreement a = compare_labels(rays.parts, nearest);
  EXPECT_LT(a.fraction(), 0.85);
}

TEST(PartLabeler, ReportsDisagreementAndMissedHandPixels) {
  const datasets::Camera cam = datasets::icvl_camera();
  const auto& k = *test::right_hand();
  HandRenderer r(test::right_hand());
  hand::HandPose p = k.rest_pose();
  place_hand(k, facing_camera_rotation(k, cam), {0, 0, 350}, p);
  r.set_pose(p);
  RenderedFrame f = r.render(cam);
  datasets::DepthImage measured = f.depth;
  int pushed = 0, added = 0;
  for (int v = 0; v < cam.height_px; ++v)
    for (int u = 0; u < cam.width_px; ++u) {
      if (measured.valid(u, v) && (u + v) % 10 == 0) {
        measured.set(u, v, measured.depth_mm(u, v) + 60.0f);  // the sensor sees 60 mm farther
        ++pushed;
      }
    }
  // A point 10 mm beside the index tip where the model has no surface: a missed hand pixel.
  const Eigen::Vector3d tip = k.canonical_joints(p).xyz_mm.col(datasets::canonical::kIndexTip);
  // Walk up from the tip to the first pixel off the model (inside the image).
  for (int dv = -1; dv >= -40 && !added; --dv) {
    const Eigen::Vector3d uvd = cam.xyz_to_uvd(tip);
    const int u = static_cast<int>(std::round(uvd.x())), v = static_cast<int>(std::round(uvd.y())) + dv;
    ASSERT_TRUE(cam.contains(u, v)) << "the index tip is too close to the image border for this test";
    if (!f.depth.valid(u, v)) {
      measured.set(u, v, static_cast<float>(tip.z()));
      if (nearest_segment(bone_segments(r.rig(), r.joint_transforms()), cam.uvd_to_xyz(Eigen::Vector3d(u, v, tip.z()))).second < 30) ++added;
      else measured.invalidate(u, v);
    }
  }
  ASSERT_EQ(added, 1);
  const LabelResult l = label_by_ray_casting(r, measured, cam, {20.0, 30.0, PacketWidth::k8});
  EXPECT_EQ(l.stats.measured_behind, static_cast<std::size_t>(pushed));
  EXPECT_EQ(l.stats.missed_hand, 1u);
  EXPECT_EQ(l.stats.measured_front, 0u);
  EXPECT_NEAR(l.stats.unlabelled_fraction(), double(pushed + 1) / l.stats.hand_pixels(), 1e-12);
}

TEST(HandIk, RecoversASampledPoseFromItsJoints) {
  const datasets::Camera cam = datasets::icvl_camera();
  const auto k = test::right_hand();
  PoseSampler sampler(k, hand::JointLimits::anatomical(), {}, cam);
  const hand::HandIk ik(k, hand::JointLimits::anatomical());
  double worst_mean = 0;
  for (int i = 0; i < 10; ++i) {
    core::FrameRandomStream rng(7, i);
    const hand::HandPose truth = sampler.sample(rng);
    const hand::HandIkResult fit = ik.fit(k->canonical_joints(truth));
    EXPECT_EQ(fit.valid_joints, 21);
    worst_mean = std::max(worst_mean, fit.mean_residual_mm);
    EXPECT_TRUE(hand::JointLimits::anatomical().contains(fit.pose));
  }
  EXPECT_LT(worst_mean, 1.0);
}

TEST(HandIk, FewerThanThreePalmJointsIsAnError) {
  const hand::HandIk ik(test::right_hand(), hand::JointLimits::anatomical());
  datasets::JointPositions j = test::right_hand()->canonical_joints(test::right_hand()->rest_pose());
  j.valid[datasets::canonical::kWrist] = j.valid[datasets::canonical::kIndexMcp] = j.valid[datasets::canonical::kMiddleMcp] = j.valid[datasets::canonical::kRingMcp] = 0;
  EXPECT_THROW(ik.fit(j), core::Error);
}

// Noise-free synthetic ICVL frames with the IK that fits their joints (the round trips below).
struct NoiseFreeFrames {
  static SynthSettings settings(std::size_t frames, std::uint64_t seed) {
    SynthSettings s;
    s.camera = "icvl";
    s.frames = frames;
    s.seed = seed;
    s.noise = DepthNoiseSettings::preset("none");
    return s;
  }
  NoiseFreeFrames(std::size_t frames, std::uint64_t seed)
      : gen(settings(frames, seed)), renderer(gen.make_renderer()), ik(gen.kinematics(), hand::JointLimits::anatomical()) {}
  SyntheticFrameGenerator gen;
  std::unique_ptr<HandRenderer> renderer;
  hand::HandIk ik;
};

// The acceptance round trip: synthesise, keep only the joints, fit by IK, relabel by ray casting.
TEST(RoundTrip, RelabellingSynthesisedJointsReproducesTheRenderersLabels) {
  const NoiseFreeFrames fx(24, 11);
  const SyntheticFrameGenerator& gen = fx.gen;
  auto& renderer = fx.renderer;
  HandRenderer fit_renderer(gen.kinematics());
  const hand::HandIk& ik = fx.ik;
  const SynthSettings& s = gen.settings();
  LabelAgreement total;
  double joint_error_sum = 0;
  int joints = 0;
  for (std::size_t i = 0; i < s.frames; ++i) {
    const SyntheticFrame f = gen.generate(i, *renderer);
    const hand::HandIkResult fit = ik.fit(f.frame.joints);
    for (int c = 0; c < datasets::canonical::kCount; ++c) joint_error_sum += fit.residual_mm[c];
    joints += datasets::canonical::kCount;
    fit_renderer.set_pose(fit.pose);
    const LabelResult l = label_by_ray_casting(fit_renderer, f.frame.depth, gen.camera());
    total += compare_labels(*f.frame.parts, l.parts);
    // Unlabelled pixels count against the agreement: compare over every rendered hand pixel.
    for (std::size_t k = 0; k < l.parts.labels.size(); ++k)
      if (f.frame.parts->labels[k] < datasets::kLabelledPartCount && l.parts.labels[k] >= datasets::kLabelledPartCount) ++total.compared;
  }
  const double mean_joint_error = joint_error_sum / joints;
  EXPECT_LE(mean_joint_error, 3.0);
  EXPECT_GE(total.fraction(), 0.97) << "agreement over " << total.compared << " hand pixels";
  RecordProperty("mean_joint_error_mm", std::to_string(mean_joint_error));
  RecordProperty("label_agreement", std::to_string(total.fraction()));
}

TEST(RoundTrip, DepthAlignmentSlidesAHandFittedTooNearBackOntoTheMeasuredSurface) {
  // Annotations 15 mm in front of the true joints (as skin-surface annotations are): the IK fit puts
  // the model in front of the measured surface; the depth alignment slides it back by about that.
  const NoiseFreeFrames fx(6, 12);
  const SyntheticFrameGenerator& gen = fx.gen;
  auto& renderer = fx.renderer;
  HandRenderer fit_renderer(gen.kinematics());
  const hand::HandIk& ik = fx.ik;
  const SynthSettings& s = gen.settings();
  RelabelSettings plain;
  plain.label.agreement_tolerance_mm = 10.0;  // the 15 mm offset then shows as disagreement
  RelabelSettings aligned = plain;
  aligned.depth_alignment_iterations = 4;
  for (std::size_t i = 0; i < s.frames; ++i) {
    SyntheticFrame f = gen.generate(i, *renderer);
    for (int c = 0; c < f.frame.joints.size(); ++c)
      f.frame.joints.xyz_mm.col(c) -= 15.0 * f.frame.joints.xyz_mm.col(c).normalized();
    const FrameRelabel a = relabel_frame(f.frame, fit_renderer, ik, plain);
    const FrameRelabel b = relabel_frame(f.frame, fit_renderer, ik, aligned);
    EXPECT_EQ(a.depth_shift_mm, 0.0);
    EXPECT_GT(b.depth_shift_mm, 10.0) << "frame " << i;
    EXPECT_LT(b.depth_shift_mm, 20.0) << "frame " << i;
    EXPECT_GT(a.stats.unlabelled_fraction(), 0.3) << "frame " << i;
    EXPECT_LT(b.stats.unlabelled_fraction(), 0.05) << "frame " << i;
    EXPECT_GE(b.ik.mean_residual_mm, 0.0);
  }
}

}  // namespace
}  // namespace hf::labeling
