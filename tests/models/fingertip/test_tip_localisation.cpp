// Tip localisation (3D position from a disc inside the finger) and the k-curvature candidates on
// analytic blobs with known answers.
#include "models/fingertip/contour_points.hpp"

#include "models/fingertip/fingertip_candidates.hpp"
#include "models/fingertip/palm_center.hpp"
#include "models/fingertip/tip_position.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace hf::fingertip {
namespace {

// An analytic blob: `inside(u, v)` pixels at `depth(u, v)`, the arm entering from the bottom row.
struct AnalyticBlob {
  datasets::Camera cam = datasets::cvar_camera();
  datasets::DepthImage depth{cam.width_px, cam.height_px};
  HandBlob blob;
  template <typename Inside, typename Depth>
  AnalyticBlob(Inside inside, Depth depth_of) {
    blob.mask = cv::Mat::zeros(cam.height_px, cam.width_px, CV_8U);
    blob.base = cv::Mat::zeros(cam.height_px, cam.width_px, CV_8U);
    for (int v = 0; v < cam.height_px; ++v)
      for (int u = 0; u < cam.width_px; ++u)
        if (inside(u, v)) {
          depth.set(u, v, static_cast<float>(depth_of(u, v)));
          blob.mask.at<std::uint8_t>(v, u) = 255;
          if (v >= cam.height_px - 2) blob.base.at<std::uint8_t>(v, u) = 255;
        }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(blob.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    blob.contour = *std::max_element(contours.begin(), contours.end(),
                                     [](const auto& a, const auto& b) { return a.size() < b.size(); });
    blob.arm_anchor_px = {160, static_cast<double>(cam.height_px - 1)};
  }
  PixelCloud cloud() const { return PixelCloud(depth, cam); }
};

// Index of the contour pixel nearest to `p`.
int nearest_contour_index(const ContourPoints& c, cv::Point p) {
  int best = 0;
  for (int i = 1; i < c.size(); ++i)
    if (std::hypot(c.pixel(i).x - p.x, c.pixel(i).y - p.y) < std::hypot(c.pixel(best).x - p.x, c.pixel(best).y - p.y))
      best = i;
  return best;
}

TEST(TipPosition, DepthComesFromInsideTheFingerNotFromItsRim) {
  // A vertical finger 16 px wide at 500 mm whose outermost 2 px read 560 mm (mixed rim depths).
  const AnalyticBlob a([](int u, int v) { return std::abs(u - 160) <= 8 && v >= 50; },
                       [](int u, int v) { return std::abs(u - 160) >= 7 || v <= 51 ? 560.0 : 500.0; });
  const PixelCloud cloud = a.cloud();
  const FingertipSettings s;
  const ContourPoints contour(a.blob.contour, cloud, a.blob.mask, a.cam, s.median_window_px);
  const int tip = nearest_contour_index(contour, {160, 50});
  ASSERT_NEAR(contour.depth_mm(tip), 560.0f, 1e-3);  // the rim reading
  const Keypoint k = locate_fingertip(tip, contour, a.blob, cloud, a.cam, s);
  ASSERT_TRUE(k.valid);
  // Pulled tip_inset_mm into the finger at the rim's scale, straight down the finger's axis.
  EXPECT_NEAR(k.uv_px.x(), 160.0, 0.5);
  EXPECT_NEAR(k.uv_px.y(), 50.0 + s.tip_inset_mm * a.cam.fx_px / 560.0, 0.5);
  // Depth: the finger's 500 mm, plus the offset along the viewing ray; the point is on that ray.
  const Eigen::Vector3d on_ray = a.cam.uvd_to_xyz(Eigen::Vector3d(k.uv_px.x(), k.uv_px.y(), 500.0));
  EXPECT_NEAR((k.xyz_mm - on_ray).norm(), s.finger_radius_mm, 1e-6);
  EXPECT_NEAR((k.xyz_mm - on_ray).normalized().dot(on_ray.normalized()), 1.0, 1e-9);
}

TEST(TipPosition, FallsBackToTheContourPointWhenThePulledPointLeavesTheBlob) {
  const AnalyticBlob a([](int u, int v) { return std::abs(u - 160) <= 8 && v >= 50; },
                       [](int, int) { return 500.0; });
  const PixelCloud cloud = a.cloud();
  FingertipSettings s;
  s.tip_inset_mm = 500;  // 224 px: below the image
  const ContourPoints contour(a.blob.contour, cloud, a.blob.mask, a.cam, s.median_window_px);
  const int tip = nearest_contour_index(contour, {160, 50});
  const Keypoint k = locate_fingertip(tip, contour, a.blob, cloud, a.cam, s);
  EXPECT_TRUE(k.valid);
  EXPECT_EQ(k.xyz_mm, contour.xyz_mm(tip).cast<double>());
  EXPECT_EQ(k.uv_px, Eigen::Vector2d(contour.pixel(tip).x, contour.pixel(tip).y));
}

TEST(CurvatureCandidates, AShortFingerInsideTheHullIsFoundOnlyByCurvature) {
  // Palm disc (22 px = 49 mm at 500 mm), an arm from the bottom edge, two long fingers and a short
  // middle one whose tip lies below the line joining the long tips: no convex-hull vertex.
  const cv::Point palm(160, 150);
  auto finger = [](int u, int v, int axis_u, int tip_v) {
    const int half = 4;  // 9 px = 20 mm wide, round tip
    if (std::abs(u - axis_u) > half || v > 150) return false;
    if (v >= tip_v + half) return true;
    return (u - axis_u) * (u - axis_u) + (v - tip_v - half) * (v - tip_v - half) <= half * half;
  };
  auto inside = [&](int u, int v) {
    if ((u - palm.x) * (u - palm.x) + (v - palm.y) * (v - palm.y) <= 22 * 22) return true;
    if (v >= palm.y && std::abs(u - palm.x) <= 12) return true;  // the arm
    return finger(u, v, 140, 88) || finger(u, v, 160, 100) || finger(u, v, 180, 88);
  };
  const AnalyticBlob a(inside, [](int, int) { return 500.0; });
  const PixelCloud cloud = a.cloud();
  const PalmCircle circle = find_palm_center(a.blob, cloud, a.cam);
  FingertipSettings s;
  const ContourPoints contour(a.blob.contour, cloud, a.blob.mask, a.cam, s.median_window_px);
  auto detected_near = [&](const FingertipDetection& d, cv::Point p) {
    for (int i : d.fingertips)
      if (std::hypot(contour.pixel(i).x - p.x, contour.pixel(i).y - p.y) <= 3) return true;
    return false;
  };
  s.curvature_candidates = false;
  const FingertipDetection hull_only = detect_fingertips(a.blob, contour, circle, s, a.cam.width_px, a.cam.height_px);
  EXPECT_TRUE(detected_near(hull_only, {140, 88}));
  EXPECT_TRUE(detected_near(hull_only, {180, 88}));
  EXPECT_FALSE(detected_near(hull_only, {160, 100}));
  s.curvature_candidates = true;
  const FingertipDetection both = detect_fingertips(a.blob, contour, circle, s, a.cam.width_px, a.cam.height_px);
  EXPECT_TRUE(detected_near(both, {140, 88}));
  EXPECT_TRUE(detected_near(both, {180, 88}));
  EXPECT_TRUE(detected_near(both, {160, 100}));
  EXPECT_EQ(both.fingertips.size(), 3u);  // one per finger: merged, no valley or palm-edge peaks
  bool short_tip_from_curvature = false;
  for (const auto& k : both.candidates)
    if (k.accepted && k.from_curvature &&
        std::hypot(contour.pixel(k.contour_index).x - 160, contour.pixel(k.contour_index).y - 100) <= 3)
      short_tip_from_curvature = true;
  EXPECT_TRUE(short_tip_from_curvature);
}

}  // namespace
}  // namespace hf::fingertip
