// Stage tests of the AR-glasses hand model estimator on analytic scenes with known answers.
#include "models/fingertip/hand_blobs.hpp"

#include "cvar_sized_hand.hpp"
#include "labeling/fingertip_scenes/synthetic_hand.hpp"
#include "models/fingertip/hand_model_estimator.hpp"
#include "models/fingertip/palm_center.hpp"
#include "models/fingertip/plane_removal.hpp"

#include <gtest/gtest.h>

namespace hf::fingertip {
namespace {

labeling::SyntheticHandPose open_hand() { return test::cvar_sized_open_hand(); }

bool blob_contains(const HandBlob& b, const datasets::Camera& cam, const Eigen::Vector3d& xyz) {
  const Eigen::Vector3d uvd = cam.xyz_to_uvd(xyz);
  return b.mask.at<std::uint8_t>(static_cast<int>(uvd.y()), static_cast<int>(uvd.x())) != 0;
}

TEST(PlaneRemoval, WallBehindTheHandIsRemovedAndTheHandKept) {
  const datasets::Camera cam = datasets::cvar_camera();
  const labeling::SyntheticHandPose pose = open_hand();
  labeling::DepthScene scene(cam);
  scene.add_plane({0, 0, pose.palm_center_mm.z() + 14 * pose.scale}, {0, 0, -1});  // the back of the hand touches it
  const labeling::SyntheticHand hand = labeling::add_synthetic_hand(scene, pose);
  const datasets::DepthImage depth = hand.scene.render();
  PixelCloud cloud(depth, cam);
  const PlaneRemovalResult r = remove_planes(cloud, cam, PlaneSettings{});
  ASSERT_EQ(r.planes.size(), 1u);
  // The fitted plane is the wall z = const.
  EXPECT_NEAR(r.planes[0].coefficients.x(), 0.0, 1e-3);
  EXPECT_NEAR(r.planes[0].coefficients.y(), 0.0, 1e-3);
  EXPECT_NEAR(r.planes[0].coefficients.z(), pose.palm_center_mm.z() + 14 * pose.scale, 0.5);
  EXPECT_LT(r.planes[0].rms_mm, 0.5);
  // Wall pixels away from the hand are gone; the palm centre and every fingertip's pixel stay.
  EXPECT_FALSE(cloud.ok(5, 5));
  EXPECT_FALSE(cloud.ok(314, 5));
  const Eigen::Vector3d palm = cam.xyz_to_uvd(hand.palm_center_mm);
  EXPECT_TRUE(cloud.ok(static_cast<int>(palm.x()), static_cast<int>(palm.y())));
  for (const auto& tip : hand.extended_tips_mm) {
    const Eigen::Vector3d t = cam.xyz_to_uvd(tip);
    EXPECT_TRUE(cloud.ok(static_cast<int>(t.x()), static_cast<int>(t.y()))) << tip.transpose();
  }
}

TEST(PlaneRemoval, CurvedSurfacesAreNotPlanes) {
  const datasets::Camera cam = datasets::cvar_camera();
  labeling::DepthScene scene(cam);
  scene.add_sphere({0, 0, 900}, 400);  // a large ball fills the view
  PixelCloud cloud(scene.render(), cam);
  const PlaneRemovalResult r = remove_planes(cloud, cam, PlaneSettings{});
  EXPECT_TRUE(r.planes.empty());
  EXPECT_EQ(r.removed_pixels, 0u);
}

TEST(HandBlobs, HandTouchingAPlaneIsStillFound) {
  const datasets::Camera cam = datasets::cvar_camera();
  const labeling::SyntheticHandPose pose = open_hand();
  labeling::DepthScene scene(cam);
  scene.add_plane({0, 0, pose.palm_center_mm.z() + 14 * pose.scale}, {0, 0, -1});
  const labeling::SyntheticHand hand = labeling::add_synthetic_hand(scene, pose);
  PixelCloud cloud(hand.scene.render(), cam);
  remove_planes(cloud, cam, PlaneSettings{});
  const BlobSearchResult blobs = find_hand_blobs(cloud, cam, BlobSettings{});
  ASSERT_EQ(blobs.kept.size(), 1u);
  EXPECT_TRUE(blob_contains(blobs.kept[0], cam, hand.palm_center_mm));
  EXPECT_TRUE(blobs.kept[0].arm_cut);
  EXPECT_GE(blobs.kept[0].area_m2, BlobSettings{}.min_area_m2);
  EXPECT_LE(blobs.kept[0].area_m2, BlobSettings{}.max_area_m2);
  EXPECT_GT(blobs.kept[0].contour.size(), 100u);
}

TEST(HandBlobs, WithoutPlaneRemovalTheTouchingHandMergesIntoTheWall) {
  // The reason for stage 1: flood fill alone joins the hand to the wall it touches, and the joint
  // cluster is far outside the area window.
  const datasets::Camera cam = datasets::cvar_camera();
  const labeling::SyntheticHandPose pose = open_hand();
  labeling::DepthScene scene(cam);
  scene.add_plane({0, 0, pose.palm_center_mm.z() + 14 * pose.scale}, {0, 0, -1});
  PixelCloud cloud(labeling::add_synthetic_hand(scene, pose).scene.render(), cam);
  BlobSettings s;
  s.max_arm_length_mm = 0;  // no forearm cut, so the cluster keeps all it reached
  const BlobSearchResult blobs = find_hand_blobs(cloud, cam, s);
  EXPECT_TRUE(blobs.kept.empty());
  ASSERT_FALSE(blobs.rejected_area_m2.empty());
  EXPECT_GT(blobs.rejected_area_m2[0], s.max_area_m2);
}

TEST(HandBlobs, AHandMergedWithASurfaceIsKeptAroundAFurtherFarEnd) {
  // As on CVAR P4's desk (which stage 1 does not find): a surface 300 mm behind the hand, beside
  // the forearm (either side: the geodesic distance does not depend on the scan order), from the
  // bottom edge to the top, joined to the forearm by a ramp (depth continuous, so one cluster). The
  // cluster's geodesically farthest pixel is the surface's top, and the cut around it alone drops
  // the hand.
  for (const double side : {-1.0, 1.0}) {
    SCOPED_TRACE(side < 0 ? "desk left of the forearm" : "desk right of the forearm");
    const datasets::Camera cam = datasets::cvar_camera();
    const labeling::SyntheticHandPose pose = open_hand();
    labeling::DepthScene scene(cam);
    const Eigen::Vector3d& c = pose.palm_center_mm;
    const double desk_z = c.z() + 300;
    const double near_x = c.x() + side * 170, far_x = c.x() + side * 700;
    scene.add_box({std::min(near_x, far_x), -1000, desk_z}, {std::max(near_x, far_x), 1000, desk_z + 50});
    scene.add_capsule(c + Eigen::Vector3d(0, 215, -27), Eigen::Vector3d(c.x() + side * 260, c.y() + 215, desk_z), 25);
    const labeling::SyntheticHand hand = labeling::add_synthetic_hand(scene, pose);
    const PixelCloud cloud(hand.scene.render(), cam);
    auto hand_kept = [&](const BlobSearchResult& r) {
      for (const auto& b : r.kept)
        if (blob_contains(b, cam, hand.palm_center_mm)) return true;
      return false;
    };
    BlobSettings one_end;
    one_end.far_end_candidates = 1;
    const BlobSearchResult before = find_hand_blobs(cloud, cam, one_end);
    EXPECT_FALSE(hand_kept(before));
    const BlobSearchResult after = find_hand_blobs(cloud, cam, BlobSettings{});
    EXPECT_TRUE(hand_kept(after));
    for (const auto& b : after.kept) EXPECT_GT(b.cluster_area_m2, BlobSettings{}.max_cluster_area_m2);
    // End to end (stage 1 off, as when it misses the desk): the hand, not a piece of the desk.
    EstimatorSettings es;
    es.planes.enabled = false;
    const HandModel m = HandModelEstimator(es).estimate(hand.scene.render(), cam);
    ASSERT_TRUE(m.found);
    EXPECT_LT((m.palm_center.xyz_mm - hand.palm_center_mm).norm(), 40.0);
  }
  // A cluster no larger than a hand and forearm gets one far end only.
  const datasets::Camera cam = datasets::cvar_camera();
  const labeling::SyntheticHandPose pose = open_hand();
  labeling::DepthScene alone(cam);
  const BlobSearchResult single = find_hand_blobs(PixelCloud(labeling::add_synthetic_hand(alone, pose).scene.render(), cam), cam,
                                                  BlobSettings{});
  ASSERT_EQ(single.kept.size() + single.rejected_area_m2.size(), 1u);
}

TEST(HandBlobs, BlobsAwayFromTheBottomEdgeAreIgnored) {
  const datasets::Camera cam = datasets::cvar_camera();
  labeling::DepthScene scene(cam);
  scene.add_sphere({0, -40, 500}, 60);  // floating, does not reach the bottom rows
  PixelCloud cloud(scene.render(), cam);
  EXPECT_TRUE(find_hand_blobs(cloud, cam, BlobSettings{}).kept.empty());
}

TEST(PalmCenter, DiscCentreIsItsCentre) {
  const datasets::Camera cam = datasets::cvar_camera();
  datasets::DepthImage depth(cam.width_px, cam.height_px);
  HandBlob blob;
  blob.mask = cv::Mat::zeros(cam.height_px, cam.width_px, CV_8U);
  const cv::Point c(150, 110);
  const int r = 30;
  for (int v = 0; v < cam.height_px; ++v)
    for (int u = 0; u < cam.width_px; ++u)
      if ((u - c.x) * (u - c.x) + (v - c.y) * (v - c.y) <= r * r) {
        depth.set(u, v, 500.0f);
        blob.mask.at<std::uint8_t>(v, u) = 255;
      }
  const PixelCloud cloud(depth, cam);
  const PalmCircle palm = find_palm_center(blob, cloud, cam);
  EXPECT_LE(std::hypot(palm.center_px.x - c.x, palm.center_px.y - c.y), 1.0);
  EXPECT_NEAR(palm.radius_px, r, 1.5);
  EXPECT_NEAR(palm.radius_mm, r * 500.0 / cam.fx_px, 500.0 / cam.fx_px * 1.5);
  EXPECT_NEAR(palm.center_mm.z(), 500.0f, 1e-3);
}

TEST(PalmCenter, NearerWiderForearmDoesNotWinOverThePalm) {
  // Metric radius: a forearm strip nearer the camera is wider in pixels than the palm disc, but
  // narrower in millimetres.
  const datasets::Camera cam = datasets::cvar_camera();
  datasets::DepthImage depth(cam.width_px, cam.height_px);
  HandBlob blob;
  blob.mask = cv::Mat::zeros(cam.height_px, cam.width_px, CV_8U);
  auto put = [&](int u, int v, float d) {
    depth.set(u, v, d);
    blob.mask.at<std::uint8_t>(v, u) = 255;
  };
  for (int v = 0; v < cam.height_px; ++v)
    for (int u = 0; u < cam.width_px; ++u) {
      if ((u - 160) * (u - 160) + (v - 80) * (v - 80) <= 25 * 25) put(u, v, 600.0f);       // palm: 25 px at 600 mm
      else if (v > 100 && std::abs(u - 160) <= 28) put(u, v, 300.0f);                      // forearm: 28 px at 300 mm
    }
  const PalmCircle palm = find_palm_center(blob, PixelCloud(depth, cam), cam);
  EXPECT_LE(std::hypot(palm.center_px.x - 160, palm.center_px.y - 80), 2.0);
}

TEST(Fingertips, FiveExtendedFingersGiveFiveFingertipsWithinOneCentimetre) {
  const datasets::Camera cam = datasets::cvar_camera();
  for (double roll : {-15.0, 0.0, 15.0}) {
    labeling::SyntheticHandPose pose = open_hand();
    pose.roll_deg = roll;
    const labeling::SyntheticHand hand = labeling::make_synthetic_hand(cam, pose);
    EstimatorSettings s;
    s.fingertips.finger_radius_mm = 10;  // the synthetic truth is the tip sphere's centre, ~10 mm behind its surface
    const HandModel m = HandModelEstimator(s).estimate(hand.scene.render(), cam);
    ASSERT_TRUE(m.found);
    ASSERT_EQ(m.detected_fingertips, 5) << "roll " << roll;
    for (const auto& tip : hand.extended_tips_mm) {
      double best = 1e9;
      for (const auto& p : m.detected_fingertips_mm()) best = std::min(best, (p - tip).norm());
      EXPECT_LT(best, 10.0) << "roll " << roll << " tip " << tip.transpose();
    }
    EXPECT_TRUE(m.wrist[0].valid && m.wrist[1].valid);
    EXPECT_TRUE(m.palm_center.valid);
    // The palm centre lies on the palm, not the forearm: within the palm's radius of its centre.
    EXPECT_LT((m.palm_center.xyz_mm - hand.palm_center_mm).norm(), 40.0);
  }
}

TEST(Fingertips, FoldedFingersAreNotReported) {
  const datasets::Camera cam = datasets::cvar_camera();
  labeling::SyntheticHandPose pose = open_hand();
  pose.extended = {false, true, true, false, false};  // a V sign
  const labeling::SyntheticHand hand = labeling::make_synthetic_hand(cam, pose);
  const EstimatorSettings s;
  const HandModel m = HandModelEstimator(s).estimate(hand.scene.render(), cam);
  ASSERT_TRUE(m.found);
  EXPECT_EQ(m.detected_fingertips, 2);
  for (const auto& tip : hand.extended_tips_mm) {
    double best = 1e9;
    for (const auto& p : m.detected_fingertips_mm()) best = std::min(best, (p - tip).norm());
    EXPECT_LT(best, 10.0);
  }
}

TEST(Fingertips, WristPointsLieEitherSideOfTheArmNearTheSetDistance) {
  const datasets::Camera cam = datasets::cvar_camera();
  const labeling::SyntheticHand hand = labeling::make_synthetic_hand(cam, open_hand());
  const EstimatorSettings s;
  const HandModel m = HandModelEstimator(s).estimate(hand.scene.render(), cam);
  ASSERT_TRUE(m.wrist[0].valid && m.wrist[1].valid);
  // One left, one right of the palm centre, both below it (the arm comes from the bottom).
  EXPECT_LT((m.wrist[0].uv_px.x() - m.palm_center.uv_px.x()) * (m.wrist[1].uv_px.x() - m.palm_center.uv_px.x()), 0);
  for (const auto& w : m.wrist) {
    EXPECT_GT(w.uv_px.y(), m.palm_center.uv_px.y());
    EXPECT_LE((w.xyz_mm - m.palm_center.xyz_mm).norm(), s.wrist.wrist_distance_mm + 5);
  }
}

}  // namespace
}  // namespace hf::fingertip
