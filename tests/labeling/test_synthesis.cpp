#include "datasets/benchmark_layouts.hpp"
#include "datasets/error.hpp"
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
#include <omp.h>
#include <sstream>

namespace hf {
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

  const DatasetPack pack(a);
  ASSERT_EQ(pack.size(), 20u);
  EXPECT_TRUE(pack.has_parts());
  EXPECT_EQ(pack.header().joint_layout, "canonical");
  EXPECT_EQ(pack.header().pose_param_names, pose_param_names());
  EXPECT_EQ(pack.header().provenance.seed, 5u);
  EXPECT_EQ(pack.header().provenance.config.at("scene").at("plane"), "table");
  // The stored pose reproduces the stored joints.
  const Frame f = pack.load(3);
  const HandPose pose = pose_from_params(pack.pose(3));
  const JointPositions j = test::right_hand()->canonical_joints(pose);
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
    EXPECT_TRUE(JointLimits::anatomical().contains(f.pose));
    std::size_t hand = 0;
    for (std::uint8_t l : f.frame.parts->labels) hand += l < kHandPartCount;
    EXPECT_GT(hand, 300u) << f.frame.id;
    const Eigen::Vector3d palm = gen.camera().xyz_to_uvd(Eigen::Vector3d(f.frame.joints.xyz_mm.col(canonical::kMiddleMcp)));
    EXPECT_TRUE(gen.camera().contains(palm.x(), palm.y())) << f.frame.id;
    EXPECT_GE(palm.z(), 150);
    EXPECT_LE(palm.z(), 550);
  }
}

TEST(DepthNoise, NoiseIsBoundedDepthDependentAndQuantised) {
  const Camera cam = icvl_camera();
  DepthImage flat(cam.width_px, cam.height_px);
  for (int v = 60; v < 180; ++v)
    for (int u = 80; u < 240; ++u) flat.set(u, v, 400.0f);
  DepthNoiseSettings s = DepthNoiseSettings::preset("tof");
  s.dropout_probability = 0;
  DepthImage noisy = flat;
  FrameRng rng(1, 0);
  apply_depth_noise(s, cam, {}, rng, noisy, nullptr);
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
  DepthImage same = flat;
  apply_depth_noise(DepthNoiseSettings::preset("none"), cam, {}, rng, same, nullptr);
  EXPECT_TRUE(std::equal(same.depth_mm().begin(), same.depth_mm().end(), flat.depth_mm().begin()));
  EXPECT_THROW(DepthNoiseSettings::preset("lidar"), Error);
}

TEST(DepthNoise, ThePreparedModelGivesTheFreeFunctionsBytes) {
  // A rendered hand with normals (grazing dropout active), both sensor models: the model's
  // precomputed unit rays must reproduce the per-pixel computation exactly.
  HandRenderer r(test::right_hand());
  for (const std::string model : {"tof", "structured_light"}) {
    const Camera cam = model == "tof" ? icvl_camera() : nyu_camera();
    HandPose pose = r.kinematics().rest_pose();
    apply_hand_shape(r.kinematics(), gesture_shape("pinch"), pose);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
    place_hand(r.kinematics(), turn * facing_camera_rotation(r.kinematics(), cam), {0, 0, 400}, pose);
    r.set_pose(pose);
    RenderSettings rs;
    rs.normals = true;
    const RenderedFrame f = r.render(cam, rs);
    ASSERT_GT(f.depth.valid_count(), 1000u);
    const DepthNoiseSettings s = DepthNoiseSettings::preset(model);
    DepthImage by_function = f.depth, by_model = f.depth;
    PartLabelImage parts_function = f.parts, parts_model = f.parts;
    FrameRng rng_function(5, 2), rng_model(5, 2);
    apply_depth_noise(s, cam, f.normals, rng_function, by_function, &parts_function);
    const DepthNoiseModel prepared(s, cam);
    prepared.apply(f.normals, rng_model, by_model, &parts_model);
    EXPECT_TRUE(std::equal(by_function.depth_mm().begin(), by_function.depth_mm().end(), by_model.depth_mm().begin())) << model;
    EXPECT_EQ(parts_function.labels, parts_model.labels) << model;
    EXPECT_EQ(rng_function.next(), rng_model.next()) << model;  // the same number of draws
    EXPECT_LT(by_model.valid_count(), f.depth.valid_count()) << model;  // the noise did drop pixels
    DepthImage wrong(cam.width_px / 2, cam.height_px);
    EXPECT_THROW(prepared.apply({}, rng_model, wrong, nullptr), Error);
  }
}

TEST(IcvlExport, TheIcvlLoaderReadsTheExportedSetBack) {
  SynthSettings s;
  s.frames = 5;
  s.noise = DepthNoiseSettings::preset("none");
  const auto pack_path = temp_path("hf_icvl_src.h5");
  write_synthetic_pack(s, pack_path, "test");
  const DatasetPack pack(pack_path);
  const auto root = temp_path("hf_icvl_export");
  EXPECT_EQ(write_icvl_dataset(pack, root), 5u);
  DatasetOptions o;
  o.split = "train";
  const OpenedDataset icvl = open_dataset("icvl", root, o);
  ASSERT_EQ(icvl.source->size(), 5u);
  const JointMapping& to_icvl = benchmark_joints("icvl").from_canonical;
  for (std::size_t i = 0; i < 5; ++i) {
    const Frame a = pack.load(i), b = icvl.source->load(i);
    ASSERT_EQ(b.depth.width(), 320);
    for (int v = 0; v < 240; ++v)
      for (int u = 0; u < 320; ++u) {
        ASSERT_EQ(a.depth.valid(u, v), b.depth.valid(u, v));
        if (a.depth.valid(u, v)) {
          ASSERT_EQ(a.depth.depth_mm(u, v), b.depth.depth_mm(u, v));
        }
      }
    const JointPositions expected = to_icvl.apply(a.joints);
    EXPECT_LT((expected.xyz_mm - b.joints.xyz_mm).cwiseAbs().maxCoeff(), 0.01);
  }
  std::filesystem::remove(pack_path);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace hf
