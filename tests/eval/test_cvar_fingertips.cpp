// The estimator on real CVAR frames (skipped when ../shared/data is absent).
#include "datasets/benchmark_layouts.hpp"

#include "datasets/cvar_loader.hpp"
#include "eval/fingertip_evaluation.hpp"
#include "eval/fingertip_visibility.hpp"

#include <filesystem>
#include <gtest/gtest.h>

namespace hf::eval {
namespace {

const std::filesystem::path kCvar = std::filesystem::path(HANDFORGE_SHARED_DATA) / "cvar";

TEST(CvarFingertips, FirstFramesOfP1) {
  if (!std::filesystem::exists(kCvar / "P1" / "joint.txt")) GTEST_SKIP() << "no CVAR data at " << kCvar;
  datasets::CvarOptions o;
  o.folders = {"P1"};
  const datasets::CvarDataset data(kCvar, o);
  eval::FingertipVisibility vis;
  eval::read_fingertip_visibility(kCvar / "P1" / "visible_fingertips.txt", vis);
  const fingertip::HandModelEstimator est{fingertip::EstimatorSettings{}};
  std::size_t frames = 0;
  const auto r = evaluate_fingertips(
      data, datasets::benchmark_joints("cvar").fingertips,
      [&](std::size_t i, const datasets::Frame&) { return i < 40 ? vis.find(data.image_path(i).string()) : nullptr; }, est, true,
      [&] { ++frames; });
  EXPECT_EQ(frames, data.size());
  ASSERT_EQ(r.folders.size(), 1u);
  const auto& p1 = r.folders[0];
  EXPECT_EQ(p1.folder, "P1");
  EXPECT_EQ(p1.frames, 40u);
  EXPECT_EQ(p1.frames_with_hand, 40u);  // the hand blob is found in every frame
  // Frame 0 is an open hand with all five tips visible (all_fingertips.txt) ...
  EXPECT_EQ(r.frames[0].visible, 5);
  // ... and the estimator finds at least four of them within 15 mm.
  EXPECT_GE(r.frames[0].correct, 4);
  EXPECT_GT(p1.accuracy(), 0.5);
  std::size_t missed = 0;
  for (const auto& [stage, n] : p1.missed_by_stage) missed += n;
  EXPECT_EQ(missed, p1.visible_tips - p1.correct_tips);  // every miss is attributed to one stage
  // The annotation agrees with the image's depth for most visible tips (the open hand of the first
  // frames), never for more than the visible ones.
  EXPECT_LE(p1.visible_tips_depth_agrees, p1.visible_tips);
  EXPECT_GT(p1.depth_agreement(), 0.8);
  EXPECT_EQ(paper_fingertip_accuracy("P1").value(), 0.987);
}

}  // namespace
}  // namespace hf::eval
