#include "toy_database.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/camera.hpp"
#include "datasets/core/random_stream.hpp"
#include "models/hand/hand_pose.hpp"

#include <algorithm>
#include <cmath>

namespace hf::retrieval::testing {

TinyImage ellipse_image(double cx, double cy, double a, double b, double slope) {
  TinyImage t;
  for (int j = 0; j < kTinySide; ++j)
    for (int i = 0; i < kTinySide; ++i) {
      const double x = (i - cx) / a, y = (j - cy) / b;
      t[j * kTinySide + i] = x * x + y * y <= 1 ? static_cast<std::uint8_t>(std::clamp(127 + slope * (i - cx), 0.0, 254.0)) : kTinyBackground;
    }
  return t;
}

RetrievalDatabase toy_database(std::size_t entries, std::size_t small, std::uint64_t seed) {
  RetrievalDatabase db;
  db.camera = datasets::icvl_camera();
  db.joint_count = datasets::canonical_layout().size();
  db.provenance.tool = "test";
  db.provenance.seed = seed;
  const int J = db.joint_count;
  core::FrameRandomStream rng(seed, 0);
  std::vector<TinyImage> images(entries);
  db.poses.resize(entries * hand::kPoseDofs);
  db.joints_mm.resize(entries * 3 * J);
  db.edges.resize(entries * kPackedEdgeBytes);
  for (std::size_t e = 0; e < entries; ++e) {
    const double a = rng.uniform(6, 24), b = rng.uniform(6, 24), cx = rng.uniform(24, 40), cy = rng.uniform(24, 40), slope = rng.uniform(-3, 3);
    images[e] = ellipse_image(cx, cy, a, b, slope);
    for (int k = 0; k < hand::kPoseDofs; ++k) db.poses[e * hand::kPoseDofs + k] = static_cast<float>(rng.uniform(-1, 1));
    for (int k = 0; k < 3 * J; ++k) db.joints_mm[e * 3 * J + k] = static_cast<float>((k % 3 == 0 ? a : b) * (k / 3 + 1) / 4 + rng.uniform(-2, 2));
    pack_edges(tiny_edges(images[e], db.tiny), db.edges.data() + e * kPackedEdgeBytes);
  }
  for (std::size_t s = 0; s < small; ++s) {
    db.small_entries.push_back(static_cast<std::uint32_t>(s * entries / small));
    db.small_tiny.insert(db.small_tiny.end(), images[db.small_entries.back()].begin(), images[db.small_entries.back()].end());
  }
  Eigen::MatrixXf rows(static_cast<Eigen::Index>(small), kTinyPixels);
  for (std::size_t s = 0; s < small; ++s) rows.row(static_cast<Eigen::Index>(s)) = tiny_vector(db.tiny_of_small(s)).transpose();
  db.image_pca = fit_pca(rows, 8);
  Eigen::MatrixXf poses(static_cast<Eigen::Index>(entries), 3 * J);
  for (std::size_t e = 0; e < entries; ++e) poses.row(static_cast<Eigen::Index>(e)) = db.joints_of(e).transpose();
  db.pose_pca = fit_pca(poses, 4);
  return db;
}

}  // namespace hf::retrieval::testing
