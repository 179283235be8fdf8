// The qualitative view: worst frames ranked by their largest joint error, drawn and listed in the
// summary and the report.
#include "datasets/community_format.hpp"
#include "eval/eval_outputs.hpp"
#include "eval/eval_run.hpp"
#include "eval/gnuplot_plots.hpp"
#include "eval/worst_frames.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <limits>

namespace hf::eval {
namespace {

namespace fs = std::filesystem;

TEST(WorstFrames, RankedByLargestJointErrorWithFailuresApart) {
  MethodEvaluation m;
  m.frames = {10, 15};
  m.joint_indices = {0, 1};
  m.errors.joint_count = 2;
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  //                frame 10    11        12          13      14 (no ground truth)
  m.errors.error_mm = {1, 3,     9, 2,     inf, 1,     2, 9,   nan, nan};
  m.frame_max_error_mm = {3, 9, inf, 9, nan};
  m.frame_mean_error_mm = {2, 5.5, inf, 5.5, nan};
  const WorstFrames w = worst_frames(m, 3);
  EXPECT_EQ(w.frames_with_failed_joints, 1u);
  ASSERT_EQ(w.frames.size(), 3u);
  EXPECT_EQ(w.frames[0].frame, 11u);  // ties keep frame order
  EXPECT_EQ(w.frames[0].worst_joint, 0);
  EXPECT_EQ(w.frames[1].frame, 13u);
  EXPECT_EQ(w.frames[1].worst_joint, 1);
  EXPECT_EQ(w.frames[2].frame, 10u);
  EXPECT_EQ(w.frames[2].evaluated_index, 0u);
  EXPECT_EQ(worst_frames(m, 0).frames.size(), 0u);
  EXPECT_EQ(worst_frames(m, 100).frames.size(), 3u);  // never more than the ranked frames
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// An ICVL-format ground truth of `frames` frames (joint j of every frame at u = 100 + j,
// v = 80 + 2 j, d = 400 mm) in DIR/labels.txt and a prediction in DIR/pred.txt, joint j of frame f at
// predicted(f, j, ground truth uvd); and the configuration that scores the one against the other.
template <typename Predicted>
EvalConfig icvl_fixture(const fs::path& dir, int frames, Predicted predicted) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  datasets::UvdTable g, p;
  g.joint_count = p.joint_count = 16;
  for (int f = 0; f < frames; ++f) {
    g.frame_names.push_back(fmt::format("test_seq_1/image_000{}.png", f));
    p.frame_names.push_back("");
    g.source_lines.push_back(f + 1);
    for (int j = 0; j < 16; ++j) {
      const std::array<double, 3> uvd{100.0 + j, 80.0 + 2 * j, 400.0};
      g.uvd.insert(g.uvd.end(), uvd.begin(), uvd.end());
      const std::array<double, 3> q = predicted(f, j, uvd);
      p.uvd.insert(p.uvd.end(), q.begin(), q.end());
    }
  }
  p.source_lines = g.source_lines;
  datasets::write_uvd_file(dir / "labels.txt", g);
  datasets::write_uvd_file(dir / "pred.txt", p);
  EvalConfig c;
  c.dataset = "icvl";
  c.gt = {dir / "labels.txt"};
  c.out = dir / "out";
  return c;
}

TEST(WorstFrames, DrawnIntoTheSummaryAndTheReport) {
  // The prediction is 2 px off everywhere, and 20 px off at the thumb tip (joint 3) of frame 1,
  // which must come first.
  EvalConfig c = icvl_fixture(fs::temp_directory_path() / "hf_worst_frames", 3, [](int f, int j, std::array<double, 3> q) {
    q[0] += f == 1 && j == 3 ? 20 : 2;
    return q;
  });
  c.methods = {MethodSpec{"mine", c.gt[0].parent_path() / "pred.txt", std::nullopt, "", ""}};
  c.plots = false;  // the worst frames need no gnuplot: the report alone asks for them
  c.worst_frames = 2;
  const core::Provenance prov{"hf-eval", "0.1.0", "test", 0, c.to_json()};
  const EvalOutputs out = write_evaluation_outputs(run_evaluation(c), prov, c.out);
  const nlohmann::json& w = out.summary["methods"]["mine"]["worst_frames"];
  ASSERT_EQ(w["frames"].size(), 2u);
  EXPECT_EQ(w["frames"][0]["frame"], 1);
  EXPECT_EQ(w["frames"][0]["worst_joint"], "thumb_tip");
  EXPECT_NEAR(w["frames"][0]["max_error_mm"].get<double>(), 20.0 * 400 / 240.99, 1e-6);
  EXPECT_EQ(w["frames"][0]["frame_id"], "test_seq_1/image_0001.png");
  EXPECT_NE(w["depth"].get<std::string>().find("label file"), std::string::npos);  // said, not silent
  const std::string png = bytes(c.out / w["frames"][0]["image"].get<std::string>());
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string html = bytes(c.out / "report.html");
  EXPECT_NE(html.find("<h2>Worst frames: mine</h2>"), std::string::npos);
  EXPECT_NE(html.find("<td>thumb_tip</td>"), std::string::npos);
  EXPECT_EQ(html.find("<h2>Figures</h2>"), std::string::npos);  // no empty heading without plots
  EXPECT_NE(html.find("icvl ground truth, icvl joints"), std::string::npos);
}

// A method without one finite joint error (every joint missing, as for a fingertip-only method on
// a full joint set) still gets its report: the figures gnuplot cannot draw are left out, not fatal.
TEST(WorstFrames, AMethodWithEveryJointMissingStillGetsItsReport) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  const double nan = std::nan("");
  EvalConfig c = icvl_fixture(fs::temp_directory_path() / "hf_all_missing", 2,
                              [nan](int, int, const std::array<double, 3>&) { return std::array<double, 3>{nan, nan, nan}; });
  c.methods = {MethodSpec{"none", c.gt[0].parent_path() / "pred.txt", std::nullopt, "", ""}};
  const core::Provenance prov{"hf-eval", "0.1.0", "test", 0, c.to_json()};
  const EvalOutputs out = write_evaluation_outputs(run_evaluation(c), prov, c.out);
  EXPECT_TRUE(fs::exists(c.out / "max_error_success.png"));
  EXPECT_FALSE(fs::exists(c.out / "per_frame_error_none.png"));
  EXPECT_FALSE(fs::exists(c.out / "per_joint_error.png"));
  EXPECT_EQ(out.summary["methods"]["none"]["worst_frames"]["frames_with_failed_joints"], 2);
  const std::string html = bytes(c.out / "report.html");
  EXPECT_NE(html.find("32 joint predictions are missing"), std::string::npos);
}

}  // namespace
}  // namespace hf::eval
