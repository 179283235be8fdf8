// The depth-gated posterior filter (models/forest/hand_parts/posterior_filter.hpp) on hand-made images.
#include "models/forest/hand_parts/posterior_filter.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

namespace hf::forest {
namespace {

constexpr int kW = 20, kH = 12, kC = 3;

struct Scene {
  std::vector<float> depth_mm = std::vector<float>(kW * kH, 0.0f);
  std::vector<std::uint32_t> pixel;  // classified pixels, ascending
  std::vector<float> posterior;      // one-hot rows
  void add(int x, int y, float d_mm, int label) {
    const auto p = static_cast<std::uint32_t>(y * kW + x);
    depth_mm[p] = d_mm;
    pixel.push_back(p);
    for (int c = 0; c < kC; ++c) posterior.push_back(c == label ? 1.0f : 0.0f);
  }
  int argmax_at(int x, int y) const {
    const auto p = static_cast<std::uint32_t>(y * kW + x);
    const std::size_t i = std::lower_bound(pixel.begin(), pixel.end(), p) - pixel.begin();
    const float* r = posterior.data() + i * kC;
    return static_cast<int>(std::max_element(r, r + kC) - r);
  }
  const float* row_at(int x, int y) const {
    const auto p = static_cast<std::uint32_t>(y * kW + x);
    return posterior.data() + (std::lower_bound(pixel.begin(), pixel.end(), p) - pixel.begin()) * kC;
  }
  void filter(double radius_mm, double gate_mm, double focal_px) {
    filter_posteriors({radius_mm, gate_mm}, depth_mm, kW, kH, focal_px, pixel, kC, posterior);
  }
};

TEST(PosteriorFilter, OffLeavesThePosteriorsAsTheyAre) {
  Scene s;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) s.add(x, y, 500.0f, (x * 7 + y) % kC);
  const std::vector<float> before = s.posterior;
  s.filter(0.0, 15.0, 100.0);
  EXPECT_EQ(s.posterior, before);
}

// A palm at 500 mm (class 0) with one stray pixel of class 1, and a finger (class 2, two pixels
// wide) lying in front of it at 450 mm: the stray pixel is outvoted by the palm around it, but the
// finger, outnumbered by the palm in every window, keeps its label because the palm behind it is
// beyond the depth gate.
TEST(PosteriorFilter, NeighboursOnTheSameSurfaceOutvoteAStrayPixelButNotAFingerInFront) {
  Scene s;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (x == 12 || x == 13) s.add(x, y, 450.0f, 2);
      else s.add(x, y, 500.0f, x == 5 && y == 6 ? 1 : 0);
    }
  // r = round(10 mm * 100 px / 500 mm) = 2 px at the palm, 2 px at the finger.
  s.filter(10.0, 15.0, 100.0);
  EXPECT_EQ(s.argmax_at(5, 6), 0);
  for (int y = 0; y < kH; ++y) {
    EXPECT_EQ(s.argmax_at(12, y), 2) << "row " << y;
    EXPECT_EQ(s.argmax_at(13, y), 2) << "row " << y;
    EXPECT_EQ(s.argmax_at(11, y), 0) << "row " << y;  // palm beside the finger: the finger does not vote
  }
  for (std::size_t i = 0; i < s.pixel.size(); ++i) {
    const float* r = s.posterior.data() + i * kC;
    EXPECT_NEAR(std::accumulate(r, r + kC, 0.0f), 1.0f, 1e-5f);
  }
  // Without the gate (a gate wider than any depth step) the palm does pull the finger's rows.
  Scene open = s;
  open.posterior.clear();
  for (std::uint32_t p : open.pixel) {
    const int x = static_cast<int>(p % kW), y = static_cast<int>(p / kW);
    const int l = x == 12 || x == 13 ? 2 : (x == 5 && y == 6 ? 1 : 0);
    for (int c = 0; c < kC; ++c) open.posterior.push_back(c == l ? 1.0f : 0.0f);
  }
  open.filter(10.0, 1000.0, 100.0);
  EXPECT_GT(open.row_at(11, 6)[2], 0.0f);
}

// The window is r_px = round(radius_mm * f_px / depth_mm) pixels either side: on a surface at
// 500 mm with f = 100 px and radius 10 mm, a pixel 2 columns away votes and one 3 columns away
// does not; at 250 mm the window doubles to 4 px.
TEST(PosteriorFilter, TheWindowKeepsItsMetricSizeAtAnyDepth) {
  for (const auto& [depth, far_x, votes] : std::vector<std::tuple<float, int, bool>>{
           {500.0f, 2, true}, {500.0f, 3, false}, {250.0f, 4, true}, {250.0f, 5, false}}) {
    Scene s;
    for (int x = 0; x < kW; ++x) s.add(x, 0, depth, x == far_x ? 1 : 0);
    s.filter(10.0, 15.0, 100.0);
    EXPECT_EQ(s.row_at(0, 0)[1] > 0.0f, votes) << "depth " << depth << " mm, vote from x = " << far_x;
  }
}

// Pixels that were not classified (a subset, or off the hand) neither vote nor take a value.
TEST(PosteriorFilter, UnclassifiedPixelsDoNotVote) {
  Scene s;
  s.add(0, 0, 500.0f, 0);
  s.depth_mm[1] = 500.0f;  // valid depth, not classified
  s.add(2, 0, 500.0f, 1);
  s.filter(10.0, 15.0, 100.0);
  EXPECT_FLOAT_EQ(s.row_at(0, 0)[0], 0.5f);  // itself and x = 2 only
  EXPECT_FLOAT_EQ(s.row_at(0, 0)[1], 0.5f);
  EXPECT_EQ(s.pixel.size(), 2u);
}

}  // namespace
}  // namespace hf::forest
