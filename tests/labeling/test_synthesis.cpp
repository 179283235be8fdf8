#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/dataset_registry.hpp"
#include "labeling/depth_noise.hpp"
#include "labeling/hand_gestures.hpp"
#include "labeling/hand_placement.hpp"
#include "labeling/icvl_export.hpp"
#include "labeling/pose_params.hpp"
#include "labeling/synthetic_frames.hpp"
#include "labeling_fixture.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <omp.h>
#include <sstream>

namespace hf::labeling {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
}

SynthSettings small_set() {
  SynthSettings s;
  s.frames = 20;
  s.seed = 5;
  s.batch_frames = 8;
  s.scene.plane = "table";
  s.scene.plane_probability = 0.5;
  s.scene.distractor_count = 1;
  return s;
}

TEST(Synthesis, SameSeedGivesIdenticalFilesOnOneAndTwoThreads) {
  const auto a = temp_path("hf_synth_1t.h5"), b = temp_path("hf_synth_2t.h5"), c = temp_path("hf_synth_seed.h5");
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  write_synthetic_pack(small_set(), a, "test");
  omp_set_num_threads(2);
  write_synthetic_pack(small_set(), b, "test");
  SynthSettings other = small_set();
  other.seed = 6;
  write_synthetic_pack(other, c, "test");
  omp_set_num_threads(saved);
  const std::string fa = slurp(a), fb = slurp(b), fc = slurp(c);
  EXPECT_GT(fa.size(), 10000u);
  EXPECT_TRUE(fa == fb) << "1-thread and 2-thread packs differ";
  EXPECT_FALSE(fa == fc) << "another seed gave the same pack";

  const datasets::DatasetPack pack(a);
  ASSERT_EQ(pack.size(), 20u);
  EXPECT_TRUE(pack.has_parts());
  EXPECT_EQ(pack.header().joint_layout, "canonical");
  EXPECT_EQ(pack.header().pose_param_names, pose_param_names());
  EXPECT_EQ(pack.header().provenance.seed, 5u);
  EXPECT_EQ(pack.header().provenance.config.at("scene").at("plane"), "table");
  // The stored pose reproduces the stored joints.
  const datasets::Frame f = pack.load(3);
  const hand::HandPose pose = pose_from_params(pack.pose(3));
  const datasets::JointPositions j = test::right_hand()->canonical_joints(pose);
  EXPECT_LT((j.xyz_mm - f.joints.xyz_mm).cwiseAbs().maxCoeff(), 0.01);  // float32 storage
  std::filesystem::remove(a);
  std::filesystem::remove(b);
  std::filesystem::remove(c);
}

TEST(Synthesis, FramesShowTheHandInsideTheImageWithinLimits) {
  SynthSettings s;
  s.frames = 30;
  const SyntheticFrameGenerator gen(s);
  auto r = gen.make_renderer();
  for (std::size_t i = 0; i < s.frames; ++i) {
    const SyntheticFrame f = gen.generate(i, *r);
    EXPECT_TRUE(hand::JointLimits::anatomical().contains(f.pose));
    std::size_t hand = 0;
    for (std::uint8_t l : f.frame.parts->labels) hand += l < datasets::kHandPartCount;
    EXPECT_GT(hand, 300u) << f.frame.id;
    const Eigen::Vector3d palm = gen.camera().xyz_to_uvd(Eigen::Vector3d(f.frame.joints.xyz_mm.col(datasets::canonical::kMiddleMcp)));
    EXPECT_TRUE(gen.camera().contains(palm.x(), palm.y())) << f.frame.id;
    EXPECT_GE(palm.z(), 150);
    EXPECT_LE(palm.z(), 550);
  }
}

TEST(DepthNoise, NoiseIsBoundedDepthDependentAndQuantised) {
  const datasets::Camera cam = datasets::icvl_camera();
  datasets::DepthImage flat(cam.width_px, cam.height_px);
  for (int v = 60; v < 180; ++v)
    for (int u = 80; u < 240; ++u) flat.set(u, v, 400.0f);
  DepthNoiseSettings s = DepthNoiseSettings::preset("tof");
  s.dropout_probability = 0;
  datasets::DepthImage noisy = flat;
  core::FrameRandomStream rng(1, 0);
  apply_depth_noise(s, cam, rng, noisy, nullptr);
  double sum = 0, sum2 = 0;
  int n = 0, dropped = 0, edge = 0;
  const double sigma = s.sigma_base_mm + s.sigma_quadratic_mm * 0.16;
  for (int v = 60; v < 180; ++v)
    for (int u = 80; u < 240; ++u) {
      const bool border = u == 80 || u == 239 || v == 60 || v == 179;
      if (!noisy.valid(u, v)) {
        ++dropped;
        edge += border;
        continue;
      }
      const float z = noisy.depth_mm(u, v);
      EXPECT_EQ(z, std::round(z));  // 1 mm quantisation
      if (border) continue;
      EXPECT_LE(std::abs(z - 400.0f), 3.5 * sigma + 0.5);
      sum += z - 400.0;
      sum2 += (z - 400.0) * (z - 400.0);
      ++n;
    }
  EXPECT_EQ(dropped, edge);  // no grazing normals, no dropout: only silhouette pixels go missing
  EXPECT_GT(edge, 0);
  EXPECT_NEAR(sum / n, 0.0, 0.1);
  EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(sigma * sigma + 1.0 / 12), 0.15);
  // The "none" model leaves the image untouched.
  datasets::DepthImage same = flat;
  apply_depth_noise(DepthNoiseSettings::preset("none"), cam, rng, same, nullptr);
  EXPECT_TRUE(std::equal(same.depth_mm().begin(), same.depth_mm().end(), flat.depth_mm().begin()));
  EXPECT_THROW(DepthNoiseSettings::preset("lidar"), core::Error);
}

TEST(DepthNoise, GrazingDropoutFollowsTheAngleBetweenSurfaceAndViewRay) {
  // A plane through (0, 0, 500 mm) tilted 70 degrees about the camera's y axis: across the image the
  // angle between its normal and each pixel's view ray sweeps through the 78-degree limit. With
  // certain grazing dropout and every other effect off, exactly the pixels beyond the limit go.
  const datasets::Camera cam = datasets::icvl_camera();
  DepthNoiseSettings s = DepthNoiseSettings::preset("tof");
  s.dropout_probability = 0;
  s.edge_drop_probability = 0;
  s.flying_pixel_probability = 0;
  s.sigma_base_mm = s.sigma_quadratic_mm = 0;
  s.quantisation_mm = 0;
  s.grazing_drop_probability = 1;
  const double tilt = 70.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d n(std::sin(tilt), 0.0, -std::cos(tilt));  // unit, towards the camera side
  const Eigen::Vector3d on_plane(0, 0, 500);
  datasets::DepthImage plane(cam.width_px, cam.height_px);
  std::vector<double> angle_deg(plane.size(), 0.0);
  for (int v = 0; v < cam.height_px; ++v)
    for (int u = 0; u < cam.width_px; ++u) {
      const Eigen::Vector3d d = cam.ray_direction(u, v);  // z = 1: the hit's t is its depth
      const double z_mm = n.dot(on_plane) / n.dot(d);
      if (!(z_mm > 100 && z_mm < 5000)) continue;
      plane.set(u, v, static_cast<float>(z_mm));
      angle_deg[static_cast<std::size_t>(v) * cam.width_px + u] =
          std::acos(std::abs(n.dot(d.normalized()))) * 180.0 / std::numbers::pi;
    }
  datasets::DepthImage noisy = plane;
  core::FrameRandomStream rng(3, 2);
  apply_depth_noise(s, cam, rng, noisy, nullptr);
  int beyond = 0, within = 0, dropped_beyond = 0, dropped_within = 0;
  for (int v = 1; v + 1 < cam.height_px; ++v)
    for (int u = 1; u + 1 < cam.width_px; ++u) {
      if (!plane.valid(u, v)) continue;
      const double a = angle_deg[static_cast<std::size_t>(v) * cam.width_px + u];
      const bool far_beyond = a > s.grazing_angle_deg + 0.2, well_within = a < s.grazing_angle_deg - 0.2;
      beyond += far_beyond;
      within += well_within;
      dropped_beyond += far_beyond && !noisy.valid(u, v);
      dropped_within += well_within && !noisy.valid(u, v);
    }
  ASSERT_GT(beyond, 1000);
  ASSERT_GT(within, 1000);
  EXPECT_EQ(dropped_beyond, beyond);
  EXPECT_EQ(dropped_within, 0);
  // The prepared model gives the free function's bytes and draws.
  datasets::DepthImage by_model = plane;
  core::FrameRandomStream rng_model(3, 2);
  const DepthNoiseModel prepared(s, cam);
  prepared.apply(rng_model, by_model, nullptr);
  EXPECT_TRUE(std::equal(noisy.depth_mm().begin(), noisy.depth_mm().end(), by_model.depth_mm().begin()));
  EXPECT_EQ(rng.next(), rng_model.next());
  // A wrong size is an error, not an out-of-bounds read.
  datasets::DepthImage wrong(cam.width_px / 2, cam.height_px);
  EXPECT_THROW(prepared.apply(rng_model, wrong, nullptr), core::Error);
}

TEST(FrameRandomStream, IntegerBernoulliMatchesTheDoubleComparison) {
  for (const double p : {0.0, 1e-9, 0.002, 0.25, 0.5, 0.7, 0.999999, 1.0}) {
    core::FrameRandomStream a(11, 4), b(11, 4);
    const std::uint64_t t = core::FrameRandomStream::threshold53(p);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
      const bool x = a.bernoulli(p), y = b.bernoulli53(t);
      ASSERT_EQ(x, y) << p;
      hits += x;
    }
    EXPECT_NEAR(hits / 20000.0, p, 0.02) << p;
  }
}

TEST(IcvlExport, TheIcvlLoaderReadsTheExportedSetBack) {
  SynthSettings s;
  s.frames = 5;
  s.noise = DepthNoiseSettings::preset("none");
  const auto pack_path = temp_path("hf_icvl_src.h5");
  write_synthetic_pack(s, pack_path, "test");
  const datasets::DatasetPack pack(pack_path);
  const auto root = temp_path("hf_icvl_export");
  EXPECT_EQ(write_icvl_dataset(pack, root), 5u);
  datasets::DatasetOptions o;
  o.split = "train";
  const datasets::OpenedDataset icvl = datasets::open_dataset("icvl", root, o);
  ASSERT_EQ(icvl.source->size(), 5u);
  const datasets::JointMapping& to_icvl = datasets::benchmark_joints("icvl").from_canonical;
  for (std::size_t i = 0; i < 5; ++i) {
    const datasets::Frame a = pack.load(i), b = icvl.source->load(i);
    ASSERT_EQ(b.depth.width(), 320);
    for (int v = 0; v < 240; ++v)
      for (int u = 0; u < 320; ++u) {
        ASSERT_EQ(a.depth.valid(u, v), b.depth.valid(u, v));
        if (a.depth.valid(u, v)) {
          ASSERT_EQ(a.depth.depth_mm(u, v), b.depth.depth_mm(u, v));
        }
      }
    const datasets::JointPositions expected = to_icvl.apply(a.joints);
    EXPECT_LT((expected.xyz_mm - b.joints.xyz_mm).cwiseAbs().maxCoeff(), 0.01);
  }
  std::filesystem::remove(pack_path);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace hf::labeling
