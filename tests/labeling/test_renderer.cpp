#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/random_stream.hpp"
#include "labeling/hand_gestures.hpp"
#include "labeling/hand_placement.hpp"
#include "labeling/hand_renderer.hpp"
#include "labeling/pose_sampler.hpp"
#include "labeling/scene_geometry.hpp"
#include "labeling_fixture.hpp"
#include "models/hand/joint_limits.hpp"

#include <gtest/gtest.h>
#include <limits>

namespace hf::labeling {
namespace {

hand::HandPose facing_pose(const char* gesture, double yaw_deg, double depth_mm, const datasets::Camera& cam) {
  const auto& k = *test::right_hand();
  hand::HandPose p = k.rest_pose();
  apply_hand_shape(k, gesture_shape(gesture), p);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() * facing_camera_rotation(k, cam);
  place_hand(k, r, {0, 0, depth_mm}, p);
  return p;
}

// Moller-Trumbore in double precision: the ray parameter of the nearest hit, or +inf.
double analytic_depth(const Eigen::Matrix3Xd& v, const Eigen::Matrix3Xi& tri, const Eigen::Vector3d& dir) {
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < tri.cols(); ++t) {
    const Eigen::Vector3d a = v.col(tri(0, t)), e1 = v.col(tri(1, t)) - a, e2 = v.col(tri(2, t)) - a;
    const Eigen::Vector3d pv = dir.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-12) continue;
    const Eigen::Vector3d tv = -a;
    const double u = tv.dot(pv) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d qv = tv.cross(e1);
    const double w = dir.dot(qv) / det;
    if (w < 0 || u + w > 1) continue;
    const double s = e2.dot(qv) / det;
    if (s > 0 && s < best) best = s;
  }
  return best;
}

TEST(HandRenderer, DepthEqualsAnalyticRayMeshDistance) {
  const datasets::Camera cam = datasets::icvl_camera();
  HandRenderer r(test::right_hand());
  const hand::HandPose pose = facing_pose("pinch", 30, 320, cam);
  r.set_pose(pose);
  const RenderedFrame f = r.render(cam, {PacketWidth::k16, true, true});
  Eigen::Matrix3Xd verts;
  r.kinematics().skin(pose, verts, nullptr);
  int hits = 0, checked = 0, edge_disagreements = 0;
  for (int v = f.region.v0; v < f.region.v1; v += 3)
    for (int u = f.region.u0; u < f.region.u1; u += 3) {
      const double t = analytic_depth(verts, r.rig().mesh.triangles, cam.ray_direction(u, v));
      ++checked;
      // Rays grazing a triangle edge may go either way in float; they are rare.
      if (std::isinf(t)) {
        edge_disagreements += f.depth.valid(u, v);
        continue;
      }
      ASSERT_TRUE(f.depth.valid(u, v)) << "pixel " << u << "," << v << " analytic " << t;
      EXPECT_NEAR(f.depth.depth_mm(u, v), t, 0.02) << "pixel " << u << "," << v;
      ++hits;
    }
  EXPECT_GT(hits, 500);
  EXPECT_GT(checked, hits);
  EXPECT_LE(edge_disagreements, 2);
  // Normals face the camera and are unit length.
  for (int v = f.region.v0; v < f.region.v1; ++v)
    for (int u = f.region.u0; u < f.region.u1; ++u)
      if (f.depth.valid(u, v)) {
        const std::size_t k = 3 * (static_cast<std::size_t>(v) * cam.width_px + u);
        const Eigen::Vector3f n(f.normals[k], f.normals[k + 1], f.normals[k + 2]);
        ASSERT_NEAR(n.norm(), 1.0f, 1e-4f);
        ASSERT_LE(n.dot(cam.ray_direction(u, v).cast<float>()), 0.0f);
      }
}

TEST(HandRenderer, MissesOutsideTheMeshAreBackgroundAndEveryWidthAgrees) {
  const datasets::Camera cam = datasets::icvl_camera();
  HandRenderer r(test::right_hand());
  r.set_pose(facing_pose("open", -20, 380, cam));
  const RenderedFrame full = r.render(cam, {PacketWidth::k1, false, true, false});
  EXPECT_EQ(full.rays_cast, static_cast<std::size_t>(cam.width_px * cam.height_px));
  for (PacketWidth w : {PacketWidth::k4, PacketWidth::k8, PacketWidth::k16}) {
    const RenderedFrame boxed = r.render(cam, {w, false, true, true});
    EXPECT_LT(boxed.rays_cast, full.rays_cast / 2);  // the hand box is a fraction of the image
    EXPECT_EQ(boxed.parts.labels, full.parts.labels);
    EXPECT_EQ(boxed.triangle_ids, full.triangle_ids);
    for (std::size_t k = 0; k < boxed.depth.size(); ++k)
      ASSERT_EQ(boxed.depth.depth_mm()[k], full.depth.depth_mm()[k]);
  }
  std::size_t hand = 0;
  for (std::size_t k = 0; k < full.parts.labels.size(); ++k) {
    ASSERT_EQ(full.parts.labels[k] == datasets::kBackgroundLabel, full.triangle_ids[k] < 0);
    ASSERT_EQ(full.parts.labels[k] == datasets::kBackgroundLabel, full.depth.valid_mask()[k] == 0);
    hand += full.parts.labels[k] < datasets::kHandPartCount;
  }
  EXPECT_GT(hand, 3000u);
}

TEST(HandRenderer, PosingRefitsTheSceneInsteadOfRebuildingIt) {
  const datasets::Camera cam = datasets::icvl_camera();
  HandRenderer r(test::right_hand());
  EXPECT_EQ(r.scene().build_count(), 1);
  r.set_pose(facing_pose("fist", 0, 300, cam));
  r.set_pose(facing_pose("open", 0, 300, cam));
  EXPECT_EQ(r.scene().build_count(), 1);
  EXPECT_EQ(r.scene().refit_count(), 2);
  // After the refit the open hand renders exactly as a fresh renderer does.
  HandRenderer fresh(test::right_hand());
  fresh.set_pose(facing_pose("open", 0, 300, cam));
  EXPECT_EQ(r.render(cam).parts.labels, fresh.render(cam).parts.labels);
}

// The per-pixel coverage culling casts only rays that can hit: over sampled poses (every distance,
// rotation and gesture the synthetic sets use, two cameras) the culled render equals casting every
// pixel of the image, pixel for pixel, while casting far fewer rays than the block culling.
TEST(HandRenderer, PixelCoverageCullingRendersExactlyWhatEveryPixelGives) {
  for (const datasets::Camera& cam : {datasets::icvl_camera(), datasets::nyu_camera()}) {
    HandRenderer r(test::right_hand());
    PoseSamplerSettings ps;
    const PoseSampler sampler(test::right_hand(), hand::JointLimits::anatomical(), ps, cam);
    std::size_t culled_rays = 0, block_rays = 0, hand_pixels = 0;
    for (std::uint64_t i = 0; i < 12; ++i) {
      core::FrameRandomStream rng(77, i);
      r.set_pose(sampler.sample(rng));
      RenderSettings all;
      all.triangle_ids = true;
      all.restrict_to_hand_box = false;
      const RenderedFrame full = r.render(cam, all);
      RenderSettings culled;
      culled.triangle_ids = true;
      culled.pixel_coverage = true;
      const RenderedFrame fast = r.render(cam, culled);
      RenderSettings compact = culled;
      compact.compact_lanes = true;
      const RenderedFrame packed = r.render(cam, compact);
      RenderSettings blocks = culled;
      blocks.pixel_coverage = false;
      const RenderedFrame coarse = r.render(cam, blocks);
      ASSERT_EQ(fast.triangle_ids, full.triangle_ids) << cam.name << " pose " << i;
      ASSERT_EQ(fast.parts.labels, full.parts.labels) << cam.name << " pose " << i;
      ASSERT_EQ(packed.triangle_ids, full.triangle_ids) << cam.name << " pose " << i;
      ASSERT_EQ(coarse.triangle_ids, full.triangle_ids) << cam.name << " pose " << i;
      EXPECT_EQ(packed.rays_cast, fast.rays_cast);
      for (std::size_t k = 0; k < full.depth.size(); ++k) {
        ASSERT_EQ(fast.depth.depth_mm()[k], full.depth.depth_mm()[k]) << cam.name << " pose " << i << " pixel " << k;
        ASSERT_EQ(packed.depth.depth_mm()[k], full.depth.depth_mm()[k]) << cam.name << " pose " << i << " pixel " << k;
        ASSERT_EQ(coarse.depth.depth_mm()[k], full.depth.depth_mm()[k]) << cam.name << " pose " << i << " pixel " << k;
      }
      culled_rays += fast.rays_cast;
      block_rays += coarse.rays_cast;
      for (std::int32_t t : full.triangle_ids) hand_pixels += t >= 0;
    }
    EXPECT_GE(culled_rays, hand_pixels);                 // every hit pixel got its ray
    EXPECT_LT(culled_rays, block_rays);                  // and fewer rays than whole blocks
    EXPECT_LT(culled_rays, hand_pixels + hand_pixels / 5) << cam.name;  // nearly all of them hit
  }
}

TEST(HandRenderer, CoveredPixelsHoldEveryHitAndNothingFarFromTheMesh) {
  const datasets::Camera cam = datasets::icvl_camera();
  HandRenderer r(test::right_hand());
  r.set_pose(facing_pose("open", 25, 300, cam));
  const PixelBox box = r.projected_box(cam, 1);
  const std::vector<std::uint8_t> mask = r.covered_pixels(cam, box);
  ASSERT_EQ(mask.size(), static_cast<std::size_t>(box.area()));
  RenderSettings all;
  all.restrict_to_hand_box = false;
  const RenderedFrame full = r.render(cam, all);
  std::size_t covered = 0, hits = 0;
  for (int v = 0; v < cam.height_px; ++v)
    for (int u = 0; u < cam.width_px; ++u) {
      const bool inside = u >= box.u0 && u < box.u1 && v >= box.v0 && v < box.v1;
      const bool c = inside && mask[static_cast<std::size_t>(v - box.v0) * (box.u1 - box.u0) + (u - box.u0)];
      if (full.depth.valid(u, v)) {
        ASSERT_TRUE(c) << "hit pixel " << u << "," << v << " not covered";
      }
      covered += c;
      hits += full.depth.valid(u, v);
    }
  EXPECT_GT(hits, 3000u);
  EXPECT_LT(covered, hits + hits / 10);  // only a thin rim of silhouette pixels whose rays miss
  // A hand reaching behind the camera plane cannot be bounded by projection.
  r.set_pose(facing_pose("open", 90, 20, cam));
  EXPECT_TRUE(r.covered_pixels(cam, r.projected_box(cam, 1)).empty());
}

TEST(HandPlacement, FacingHandHasFingersUpAndPalmTowardsTheCamera) {
  const datasets::Camera cam = datasets::icvl_camera();
  const auto& k = *test::right_hand();
  hand::HandPose p = k.rest_pose();
  place_hand(k, facing_camera_rotation(k, cam), {0, 0, 400}, p);
  const datasets::JointPositions j = k.canonical_joints(p);
  const Eigen::Vector3d wrist = j.xyz_mm.col(datasets::canonical::kWrist), mid = j.xyz_mm.col(datasets::canonical::kMiddleMcp);
  const Eigen::Vector3d palm = 0.5 * wrist + 0.125 * (j.xyz_mm.col(datasets::canonical::kIndexMcp) + mid +
                                                      j.xyz_mm.col(datasets::canonical::kRingMcp) + j.xyz_mm.col(datasets::canonical::kPinkyMcp));
  EXPECT_NEAR((palm - Eigen::Vector3d(0, 0, 400)).norm(), 0.0, 1e-9);
  EXPECT_LT((mid - wrist).normalized().y(), -0.95);  // fingers up in the image (y down)
  const Eigen::Vector3d dorsal = (k.forward(p)[hand::rig::kWrist].linear() * Eigen::Vector3d::UnitY()).normalized();
  EXPECT_GT(dorsal.z(), 0.9);  // the back of the hand faces away, the palm faces the camera
  // A right hand seen palm-on has its thumb on the image's right.
  EXPECT_GT(j.xyz_mm(0, datasets::canonical::kThumbTip), j.xyz_mm(0, datasets::canonical::kPinkyTip));
}

TEST(HandRenderer, RecycledNormalsEqualFreshOnes) {
  // A frame with a table plane (normals over most of the image), recycled, then a different pose:
  // the reused buffer must hold exactly what a fresh render writes, zeros included.
  const datasets::Camera cam = datasets::icvl_camera();
  HandRenderer r(test::right_hand()), fresh(test::right_hand());
  RenderSettings rs;
  rs.normals = true;
  r.set_pose(facing_pose("open", -20, 380, cam));
  RenderedFrame first = r.render(cam, rs);
  SceneSettings scene;
  scene.plane = "table";
  scene.distractor_count = 2;
  core::FrameRandomStream rng(3, 1);
  add_scene_geometry(scene, cam, r, rng, first);
  const PixelBox hand = first.region;
  EXPECT_GT(first.normals_box.area(), hand.area());  // the plane grew it
  r.recycle_normals(first);
  EXPECT_TRUE(first.normals.empty());
  for (const char* gesture : {"fist", "pinch"}) {
    const hand::HandPose pose = facing_pose(gesture, 25, 330, cam);
    r.set_pose(pose);
    fresh.set_pose(pose);
    RenderedFrame again = r.render(cam, rs);
    const RenderedFrame reference = fresh.render(cam, rs);
    ASSERT_EQ(again.normals.size(), reference.normals.size());
    EXPECT_TRUE(again.normals == reference.normals) << gesture;
    r.recycle_normals(again);
  }
}

}  // namespace
}  // namespace hf::labeling
