// Eq. 7's features at known depths, the offsets' disc and seed, the perturbations' keys, and the
// whole cascade on depth frames: it lowers the residual, and the same seed gives the same model
// bytes on 1 and 2 threads.
#include "models/rer/depth_features.hpp"
#include "models/rer/file_fingerprint.hpp"
#include "models/rer/frame_feature_reader.hpp"
#include "models/rer/perturbed_samples.hpp"
#include "models/rer/rer_model_file.hpp"
#include "models/rer/state_perturbation.hpp"
#include "rer_test_frames.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "models/hand/hand_kinematics.hpp"
#include "models/hand/hand_rig.hpp"

#include <gtest/gtest.h>
#include <omp.h>

namespace hf::rer {
namespace {

datasets::Frame flat_frame(float depth_mm) {
  datasets::Frame f;
  f.camera = datasets::icvl_camera();
  f.depth = datasets::DepthImage(f.camera.width_px, f.camera.height_px);
  for (int v = 0; v < f.camera.height_px; ++v)
    for (int u = 0; u < f.camera.width_px; ++u) f.depth.set(u, v, depth_mm);
  return f;
}

TEST(RerFeatures, DepthDifferencesToTheJointClampedToTheHandRange) {
  datasets::Frame f = flat_frame(400);
  FeatureSettings s;
  s.features_per_joint = 8;
  s.radius_mm = 20;
  const Eigen::Matrix2Xf offsets = draw_offsets(s, 3);
  Eigen::Matrix3Xd joints(3, 3);
  joints.col(0) = Eigen::Vector3d(0, 0, 380);     // 20 mm in front of the plane
  joints.col(1) = Eigen::Vector3d(0, 0, 100);     // 300 mm in front: clamped to D = 160
  joints.col(2) = Eigen::Vector3d(5000, 0, 400);  // projects off the image: background, +D
  std::vector<float> x(24);
  read_features(f, joints, offsets, 160, x.data());
  for (int k = 0; k < 8; ++k) {
    EXPECT_FLOAT_EQ(x[k], 20.0f);
    EXPECT_FLOAT_EQ(x[8 + k], 160.0f);
    EXPECT_FLOAT_EQ(x[16 + k], 160.0f);
  }
  // An invalid pixel under the joint reads as background; a joint behind the surface reads negative.
  f.depth.invalidate(160, 120);
  const Eigen::Matrix2Xf zero = Eigen::Matrix2Xf::Zero(2, 3);
  joints.col(0) = Eigen::Vector3d(0, 0, 380), joints.col(1) = Eigen::Vector3d(30, 0, 450);
  read_features(f, joints, zero, 160, x.data());
  EXPECT_FLOAT_EQ(x[0], 160.0f);
  EXPECT_FLOAT_EQ(x[1], -50.0f);
}

TEST(RerFeatures, OffsetsFillTheDiscAndFollowTheSeed) {
  FeatureSettings s;
  s.features_per_joint = 500;
  s.radius_mm = 20;
  const Eigen::Matrix2Xf a = draw_offsets(s, 21), b = draw_offsets(s, 21);
  EXPECT_EQ(a.cols(), 21 * 500);
  EXPECT_EQ(a, b);
  EXPECT_LE(a.colwise().norm().maxCoeff(), 20.0f);
  EXPECT_GT(a.colwise().norm().maxCoeff(), 19.0f);
  // Uniform in the disc: about a quarter inside half the radius.
  const double inner = (a.colwise().norm().array() < 10.0f).cast<double>().mean();
  EXPECT_NEAR(inner, 0.25, 0.02);
  s.seed = 1;
  EXPECT_NE(draw_offsets(s, 21), a);
}

TEST(RerPerturbation, KeyedByFrameAndPerturbationWithinTheLimits) {
  const hand::HandKinematics kinematics(std::make_shared<const hand::HandRig>(hand::load_default_hand_rig()));
  const hand::JointLimits limits = hand::JointLimits::anatomical();
  const hand::HandPose rest = kinematics.rest_pose();
  PerturbationSettings s;
  s.articulation_sd_deg = 40;
  const hand::HandPose a = perturb_pose(rest, s, limits, 3, 1), b = perturb_pose(rest, s, limits, 3, 1);
  const hand::HandPose c = perturb_pose(rest, s, limits, 3, 2), d = perturb_pose(rest, s, limits, 4, 1);
  EXPECT_EQ(a.to_vector(), b.to_vector());
  EXPECT_NE(a.to_vector(), c.to_vector());
  EXPECT_NE(a.to_vector(), d.to_vector());
  EXPECT_EQ(perturb_pose(rest, s, limits, 3, 0).to_vector(), rest.to_vector());
  EXPECT_TRUE(limits.contains(a));
  EXPECT_GT((a.wrist_position_mm - rest.wrist_position_mm).norm(), 0.1);
}

// The cascade on sphere frames: the truth is a cross 25 mm in front of the sphere, the start the
// truth moved by up to 15 mm; the depth around the start tells where the sphere is.
struct SphereProblem {
  testing::MemoryFrames frames{testing::sphere_frames(40)};
  std::vector<std::size_t> sample_frame;
  Eigen::MatrixXd start, truth;
  SphereProblem() {
    const int per_frame = 4;
    start.resize(kStateSize, 40 * per_frame);
    truth.resize(kStateSize, 40 * per_frame);
    core::RandomStream r = core::RandomStream::derive(2, 0, core::StreamPurpose::kInference, 3);
    for (int i = 0; i < 40; ++i)
      for (int p = 0; p < per_frame; ++p) {
        const int c = i * per_frame + p;
        sample_frame.push_back(static_cast<std::size_t>(i));
        const Eigen::Matrix3Xd t = testing::truth_joints(i);
        truth.col(c) = Eigen::Map<const Eigen::VectorXd>(t.data(), kStateSize);
        const Eigen::Vector3d shift(r.uniform(-15, 15), r.uniform(-15, 15), r.uniform(-15, 15));
        Eigen::Matrix3Xd s = t.colwise() + shift;
        start.col(c) = Eigen::Map<const Eigen::VectorXd>(s.data(), kStateSize);
      }
  }
};

RerModel train_on_spheres(const SphereProblem& p, int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  RerModel m;
  m.settings.features.features_per_joint = 40;
  m.settings.features.radius_mm = 40;
  m.settings.cascade.tiers = 2;
  m.settings.cascade.ridge_lambda = 10;
  m.settings.cascade.pca_max_samples = 100;
  m.depth_range_mm = 160;
  m.offsets_mm = draw_offsets(m.settings.features, 21);
  const FrameFeatureReader reader(p.frames, p.sample_frame, m.offsets_mm, m.depth_range_mm);
  std::vector<TierReport> reports;
  m.tiers = train_cascade(p.start, p.truth, reader, m.settings.cascade, &reports);
  omp_set_num_threads(before);
  m.tracker = {"/tmp/none.h5", "0000000000000000", "0000000000000000"};
  m.training_camera = datasets::icvl_camera();
  m.provenance = core::Provenance{"test"};
  for (const TierReport& t : reports) m.training_report["after"].push_back(t.mean_residual_after);
  m.training_report["before"] = reports.front().mean_residual_before;
  return m;
}

TEST(RerCascadeOnDepth, LowersTheResidualAndGivesTheSameBytesOnAnyThreadCount) {
  const SphereProblem p;
  const RerModel one = train_on_spheres(p, 1), two = train_on_spheres(p, 2);
  const double before = one.training_report["before"].get<double>(), after = one.training_report["after"][1].get<double>();
  EXPECT_LT(after, 0.5 * before) << before << " -> " << after;
  const auto dir = std::filesystem::temp_directory_path();
  save_rer_model(dir / "rer_threads_1.h5", one);
  save_rer_model(dir / "rer_threads_2.h5", two);
  EXPECT_EQ(file_fingerprint_fnv1a(dir / "rer_threads_1.h5"), file_fingerprint_fnv1a(dir / "rer_threads_2.h5"));
  // refine_joints applies the same tiers to a held-out frame's start.
  const datasets::Frame f = p.frames.load(7);
  datasets::JointPositions start(21);
  const Eigen::Matrix3Xd t = testing::truth_joints(7);
  for (int k = 0; k < 21; ++k) start.set(k, t.col(k) + Eigen::Vector3d(8, -6, 5));
  const datasets::JointPositions refined = refine_joints(one, f, start);
  EXPECT_LT((refined.xyz_mm - t).colwise().norm().mean(), (start.xyz_mm - t).colwise().norm().mean());
  EXPECT_EQ(refine_joints(one, f, start, 0).xyz_mm, start.xyz_mm);
  datasets::JointPositions missing = start;
  missing.valid[3] = 0;
  EXPECT_EQ(refine_joints(one, f, missing).xyz_mm, start.xyz_mm);
}

}  // namespace
}  // namespace hf::rer
