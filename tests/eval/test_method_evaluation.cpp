// A whole method evaluation on hand-made poses: joint subsets, invalid ground truth, missing
// predictions as failures, per-sequence figures, fingertip detection, and a 21-joint prediction
// compared on ICVL's 16 joints through the canonical layout.
#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/error.hpp"
#include "datasets/ground_truth.hpp"
#include "eval/eval_run.hpp"
#include "eval/method_evaluation.hpp"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace hf::eval {
namespace {

// Dexter1's set (five tips + palm) keeps the numbers small. Ground truth: joint j of frame f at
// (10 j, 0, 500). Prediction: shifted along x by (f + 1) mm, so every error of frame f is f + 1.
datasets::PoseSet dexter_poses(std::size_t frames, double shift_per_frame) {
  datasets::PoseSet p;
  p.joint_set = "dexter1";
  p.resize(frames, 6);
  for (std::size_t f = 0; f < frames; ++f) {
    for (int j = 0; j < 6; ++j) {
      double* x = p.xyz_mm.data() + (f * 6 + j) * 3;
      x[0] = 10.0 * j + shift_per_frame * static_cast<double>(f + 1);
      x[2] = 500;
      p.valid[f * 6 + j] = 1;
    }
    p.frame_ids[f] = fmt::format("seq/{}", f);
    p.sequences[f] = std::string(1, f < 2 ? 'a' : 'b');
  }
  return p;
}

TEST(MethodEvaluation, HandComputedFigures) {
  datasets::PoseSet gt = dexter_poses(4, 0.0);
  datasets::PoseSet pred = dexter_poses(4, 1.0);  // errors 1, 2, 3, 4 mm per frame
  gt.valid[1 * 6 + 5] = 0;                        // frame 1: palm not annotated -> not evaluated
  pred.valid[3 * 6 + 0] = 0;                      // frame 3: thumb tip missing -> a failure
  EvaluationOptions o;
  o.thresholds = {0, 4, 1};
  const MethodEvaluation m = evaluate_method("m", "mem", gt, {0, 4}, pred, o);
  EXPECT_EQ(m.frame_mean_error.count, 3u);
  EXPECT_EQ(m.frame_mean_error.failed, 1u);
  EXPECT_DOUBLE_EQ(m.frame_mean_error.mean_mm, 2.0);  // frames 0..2: 1, 2, 3
  EXPECT_DOUBLE_EQ(m.frame_mean_error.median_mm, 2.0);
  EXPECT_EQ(m.joint_error.count, 6u + 5u + 6u + 5u);
  EXPECT_EQ(m.joint_error.failed, 1u);
  // Palm (joint 5): frames 0, 2, 3 -> 1, 3, 4.
  EXPECT_DOUBLE_EQ(m.per_joint[5].mean_mm, 8.0 / 3.0);
  EXPECT_EQ(m.per_joint[0].failed, 1u);
  // Worst case at t = 0..4: frames with max <= t: {}, {0}, {0,1}, {0,1,2}, {0,1,2} (3 failed).
  EXPECT_EQ(m.max_error_success.fraction, (std::vector<double>{0, 0.25, 0.5, 0.75, 0.75}));
  // Joints: 22 scored plus the failed one in the denominator; at t = 4 all but the failure.
  EXPECT_EQ(m.joint_success.sample_count, 23u);
  EXPECT_DOUBLE_EQ(m.joint_success.fraction[4], 22.0 / 23.0);
  EXPECT_DOUBLE_EQ(m.joint_success.fraction[1], 6.0 / 23.0);
  ASSERT_EQ(m.per_sequence.size(), 2u);
  EXPECT_EQ(m.per_sequence[0].name, "a");
  EXPECT_DOUBLE_EQ(m.per_sequence[0].frame_mean_error.mean_mm, 1.5);
  EXPECT_DOUBLE_EQ(m.per_sequence[1].frame_fingertip_error.mean_mm, 3.0);  // frame 3's tips failed
  EXPECT_EQ(m.per_sequence[1].frame_fingertip_error.failed, 1u);
  EXPECT_DOUBLE_EQ(m.cumulative_mean_error_mm[2], 2.0);
}

TEST(MethodEvaluation, JointSubsetByNameAndFingertips) {
  const datasets::PoseSet gt = dexter_poses(2, 0.0);
  datasets::PoseSet pred = dexter_poses(2, 1.0);
  pred.xyz_mm[(0 * 6 + 5) * 3] += 10;  // palm of frame 0 is 11 mm off
  EvaluationOptions o;
  o.joints = expand_joint_subset({"fingertips"}, "dexter1");
  EXPECT_EQ(o.joints.size(), 5u);
  const MethodEvaluation tips = evaluate_method("m", "mem", gt, {0, 2}, pred, o);
  EXPECT_DOUBLE_EQ(tips.frame_mean_error.mean_mm, 1.5);  // the palm does not count
  o.joints = {"palm"};
  EXPECT_DOUBLE_EQ(evaluate_method("m", "mem", gt, {0, 2}, pred, o).frame_mean_error.mean_mm, 6.5);
  o.joints = {"elbow"};
  EXPECT_THROW(evaluate_method("m", "mem", gt, {0, 2}, pred, o), core::Error);
}

TEST(MethodEvaluation, FingertipDetectionWithVisibility) {
  const datasets::PoseSet gt = dexter_poses(2, 0.0);
  datasets::PoseSet pred = dexter_poses(2, 0.0);
  pred.xyz_mm[(1 * 6 + 2) * 3 + 2] += 20;  // frame 1, middle tip 20 mm off
  FingertipVisibility vis;
  vis.frames["seq/0"] = {1, 1, 1, 1, 0};
  vis.frames["seq/1"] = {1, 1, 1, 1, 1};
  EvaluationOptions o;
  o.visibility = &vis;
  const MethodEvaluation m = evaluate_method("m", "mem", gt, {0, 2}, pred, o);
  ASSERT_TRUE(m.fingertip_detection);
  EXPECT_EQ(m.fingertip_detection->visible_tips, 9u);
  EXPECT_EQ(m.fingertip_detection->correct_tips, 8u);
}

TEST(MethodEvaluation, UnorderedFingertipsAreMatchedOneToOne) {
  // Detections without finger identity: the tips arrive rotated by one slot and one is missing.
  datasets::PoseSet gt = dexter_poses(1, 0.0);
  for (int j = 0; j < 6; ++j) gt.xyz_mm[j * 3] *= 4.0;  // tips 40 mm apart: a neighbour's tip is no match
  datasets::PoseSet pred = gt;
  for (int k = 0; k < 5; ++k)
    for (int a = 0; a < 3; ++a) pred.xyz_mm[k * 3 + a] = gt.xyz_mm[((k + 1) % 5) * 3 + a];
  pred.valid[4] = 0;  // slot 4 (which holds the thumb tip) has no detection
  FingertipVisibility vis;
  vis.frames["seq/0"] = {1, 1, 1, 1, 1};
  EvaluationOptions o;
  o.visibility = &vis;
  EXPECT_EQ(evaluate_method("m", "mem", gt, {0, 1}, pred, o).fingertip_detection->correct_tips, 0u);  // by index
  pred.fingertips_unordered = true;
  const MethodEvaluation m = evaluate_method("m", "mem", gt, {0, 1}, pred, o);
  EXPECT_EQ(m.fingertip_detection->visible_tips, 5u);
  EXPECT_EQ(m.fingertip_detection->correct_tips, 4u);  // every detection finds its tip; the thumb is missed
}

TEST(MethodEvaluation, CanonicalPredictionOnIcvlThroughTheMapping) {
  // A canonical 21-joint hand; ICVL's 16 are copies of canonical joints except the palm, which
  // is 0.5 wrist + 0.125 (four finger MCPs).
  datasets::PoseSet canon;
  canon.joint_set = "canonical";
  canon.resize(1, 21);
  for (int j = 0; j < 21; ++j) {
    canon.xyz_mm[3 * j] = 3.0 * j;
    canon.xyz_mm[3 * j + 1] = -2.0 * j;
    canon.xyz_mm[3 * j + 2] = 400 + j;
    canon.valid[j] = 1;
  }
  const datasets::PoseSet icvl = datasets::to_joint_set(canon, "icvl");
  ASSERT_EQ(icvl.joint_count, 16);
  const datasets::BenchmarkJoints& b = datasets::benchmark_joints("icvl");
  EXPECT_EQ(icvl.joint(0, b.layout.index("index_tip")), canon.joint(0, datasets::canonical::kIndexTip));
  const Eigen::Vector3d palm = 0.5 * canon.joint(0, 0) +
                               0.125 * (canon.joint(0, datasets::canonical::kIndexMcp) + canon.joint(0, datasets::canonical::kMiddleMcp) +
                                        canon.joint(0, datasets::canonical::kRingMcp) + canon.joint(0, datasets::canonical::kPinkyMcp));
  EXPECT_TRUE(icvl.joint(0, 0).isApprox(palm));
  // Evaluated against itself through the mapping: zero error on all 16 joints.
  const MethodEvaluation m = evaluate_method("m", "mem", icvl, {0, 1}, datasets::to_joint_set(canon, "icvl"), {});
  EXPECT_EQ(m.joint_error.count, 16u);
  EXPECT_DOUBLE_EQ(m.frame_mean_error.mean_mm, 0.0);
  // A missing canonical wrist makes the mapped palm missing: a failure, not a silent drop.
  canon.valid[0] = 0;
  const MethodEvaluation w = evaluate_method("m", "mem", icvl, {0, 1}, datasets::to_joint_set(canon, "icvl"), {});
  EXPECT_EQ(w.joint_error.failed, 1u);
}

TEST(MethodEvaluation, NyuFullSetSelectsTheFourteenEvaluationJoints) {
  datasets::PoseSet nyu;
  nyu.joint_set = "nyu";
  nyu.resize(1, 36);
  for (int j = 0; j < 36; ++j) {
    nyu.xyz_mm[3 * j] = j;
    nyu.valid[j] = 1;
  }
  const datasets::PoseSet n14 = datasets::to_joint_set(nyu, "nyu14");
  ASSERT_EQ(n14.joint_count, 14);
  for (int k = 0; k < 14; ++k) EXPECT_EQ(n14.joint(0, k).x(), datasets::nyu_evaluation_joints()[k]);
}

}  // namespace
}  // namespace hf::eval
