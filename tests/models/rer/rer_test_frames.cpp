#include "rer_test_frames.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/random_stream.hpp"
#include "models/rer/depth_features.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::rer::testing {

const datasets::JointLayout& MemoryFrames::layout() const { return datasets::canonical_layout(); }

namespace {
Eigen::Vector3d sphere_centre(int i) { return {-40.0 + 7.0 * (i % 11), -30.0 + 9.0 * (i % 7), 380.0 + 3.0 * (i % 5)}; }
}  // namespace

Eigen::Matrix3Xd truth_joints(int i) {
  Eigen::Matrix3Xd j(3, 21);
  for (int k = 0; k < 21; ++k) j.col(k) = sphere_centre(i) + Eigen::Vector3d(3.0 * (k % 5 - 2), 3.0 * (k / 5 - 2), -25.0);
  return j;
}

std::vector<datasets::Frame> sphere_frames(int n) {
  std::vector<datasets::Frame> out;
  const datasets::Camera cam = datasets::icvl_camera();
  for (int i = 0; i < n; ++i) {
    datasets::Frame f{fmt::format("f{}", i), std::string(1, 's'), {}, {}, nullptr, {}, {}};
    f.camera = cam;
    f.layout = &datasets::canonical_layout();
    f.depth = datasets::DepthImage(cam.width_px, cam.height_px);
    const Eigen::Vector3d c = sphere_centre(i);
    for (int v = 0; v < cam.height_px; ++v)
      for (int u = 0; u < cam.width_px; ++u) {
        const Eigen::Vector3d ray = cam.ray_direction(u, v);
        double z = 420 + 0.2 * (u - cam.cx_px);  // the plane
        // Sphere: smallest t with |t·ray − c| = 30.
        const double b = ray.dot(c), a = ray.squaredNorm(), disc = b * b - a * (c.squaredNorm() - 900);
        if (disc >= 0) z = std::min(z, (b - std::sqrt(disc)) / a);
        f.depth.set(u, v, static_cast<float>(z));
      }
    f.joints = datasets::JointPositions(21);
    const Eigen::Matrix3Xd t = truth_joints(i);
    for (int k = 0; k < 21; ++k) f.joints.set(k, t.col(k));
    out.push_back(std::move(f));
  }
  return out;
}

RerModel random_model(int tiers, int f, int c) {
  core::RandomStream r = core::RandomStream::derive(11, 0, core::StreamPurpose::kInference, 2);
  RerModel m;
  m.settings.features.features_per_joint = f;
  m.settings.cascade.tiers = tiers;
  m.depth_range_mm = 160;
  m.offsets_mm = draw_offsets(m.settings.features, 21);
  const int d = 21 * f;
  for (int k = 0; k < tiers; ++k) {
    Tier t;
    t.pca.mean = Eigen::VectorXd::NullaryExpr(d, [&] { return r.normal(); });
    t.pca.basis = Eigen::MatrixXd::NullaryExpr(d, c, [&] { return r.normal(); }).cast<float>().cast<double>();
    t.pca.variance = Eigen::VectorXd::LinSpaced(c, 5.0, 1.0);
    t.pca.total_variance = t.pca.variance.sum() + 1;
    t.ridge.r = Eigen::MatrixXd::NullaryExpr(63, c, [&] { return 0.01 * r.normal(); });
    t.ridge.b = Eigen::VectorXd::NullaryExpr(63, [&] { return r.normal(); });
    t.fold();
    m.tiers.push_back(std::move(t));
  }
  m.tracker = {"/tmp/no-tracker.h5", "0123456789abcdef", "fedcba9876543210"};
  m.training_camera = datasets::icvl_camera();
  m.provenance = core::Provenance{"test"};
  m.training_report = {{"samples", 3}};
  return m;
}

}  // namespace hf::rer::testing
