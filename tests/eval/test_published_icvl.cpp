// The published ICVL numbers, reproduced from the real label and result files to three decimals.
#include "datasets/camera.hpp"

#include "datasets/community_format.hpp"
#include "datasets/core/error.hpp"
#include "datasets/pose_set.hpp"
#include "eval/method_evaluation.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

namespace hf::eval {
namespace {

namespace fs = std::filesystem;
const fs::path kIcvl = fs::path(HANDFORGE_SHARED_DATA) / "icvl";

datasets::PoseSet icvl_file(const fs::path& p, bool ground_truth) {
  return datasets::pose_set_from_uvd(datasets::read_uvd_file(p, 16), datasets::icvl_camera(), "icvl", p.stem().string(), ground_truth);
}

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

class PublishedIcvl : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kIcvl / "test_seq_1.txt")) GTEST_SKIP() << "no shared ICVL data at " << kIcvl;
    gt_ = datasets::concatenate({icvl_file(kIcvl / "test_seq_1.txt", true), icvl_file(kIcvl / "test_seq_2.txt", true)});
  }
  MethodEvaluation evaluate(const std::string& file, FrameRange frames) const {
    const datasets::PoseSet pred = icvl_file(kIcvl / "results" / file, false);
    return evaluate_method(file, file, datasets::select_frames(gt_, frames.begin, frames.end), frames, pred, {});
  }
  datasets::PoseSet gt_;
};

TEST_F(PublishedIcvl, GroundTruthHasBothSequences) {
  ASSERT_EQ(gt_.size(), 1596u);
  EXPECT_EQ(gt_.sequences.front(), "test_seq_1");
  EXPECT_EQ(gt_.sequences.back(), "test_seq_2");
  EXPECT_EQ(gt_.frame_ids.front(), "test_seq_1/image_0000.png");
}

TEST_F(PublishedIcvl, LatentRegressionForest) {
  const MethodEvaluation m = evaluate("CVPR14_LRF_Results.txt", {0, 1596});
  EXPECT_EQ(round3(m.frame_mean_error.mean_mm), 12.578);
  EXPECT_EQ(std::round(m.max_error_success.fraction_at(40) * 1e4) / 1e4, 0.7086);
  EXPECT_EQ(m.frame_mean_error.failed, 0u);
}

TEST_F(PublishedIcvl, Ren4x6x6) {
  EXPECT_EQ(round3(evaluate("ICIP17_ICVL_REN_4x6x6.txt", {0, 1596}).frame_mean_error.mean_mm), 7.628);
}

TEST_F(PublishedIcvl, V2VPoseNet) {
  const MethodEvaluation m = evaluate("CVPR18_ICVL_V2V_PoseNet.txt", {0, 1596});
  EXPECT_EQ(round3(m.frame_mean_error.mean_mm), 6.284);
  EXPECT_EQ(std::round(m.max_error_success.fraction_at(40) * 1e4) / 1e4, 0.9718);
}

TEST_F(PublishedIcvl, DeepPriorOnFirstSequence) {
  const MethodEvaluation m = evaluate("CVWW15_ICVL_Prior.txt", {0, 702});
  EXPECT_EQ(round3(m.frame_mean_error.mean_mm), 10.427);
  ASSERT_EQ(m.per_sequence.size(), 1u);
  EXPECT_EQ(m.per_sequence[0].name, "test_seq_1");
}

TEST_F(PublishedIcvl, DeepPriorOverBothSequencesIsACountMismatch) {
  EXPECT_THROW(evaluate("CVWW15_ICVL_Prior.txt", {0, 1596}), core::Error);
}

}  // namespace
}  // namespace hf::eval
