#include "models/lrf/lrf_prediction.hpp"

#include "datasets/core/error.hpp"
#include "models/forest/hand_parts/probe_image.hpp"
#include "models/pose_regression/centred_depth_feature.hpp"
#include "models/segmentation/hand_region.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace hf::lrf {

namespace {
constexpr int kMaxIterations = 30;
constexpr double kToleranceMm = 0.05;

Eigen::Vector3d shift_from(Eigen::Vector3d x, std::span<const Eigen::Vector3d> votes, double bandwidth_mm) {
  const double inv_b2 = 1.0 / (bandwidth_mm * bandwidth_mm);
  for (int it = 0; it < kMaxIterations; ++it) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weight = 0;
    for (const Eigen::Vector3d& v : votes) {
      const double k = std::exp(-(x - v).squaredNorm() * inv_b2);
      sum += k * v, weight += k;
    }
    if (weight <= 0) return x;  // far from every vote (cannot happen from a vote's start)
    const Eigen::Vector3d next = sum / weight;
    const bool done = (next - x).norm() < kToleranceMm;
    x = next;
    if (done) break;
  }
  return x;
}
}  // namespace

Eigen::Vector3d mode_nearest(std::span<const Eigen::Vector3d> votes, const Eigen::Vector3d& reference, double bandwidth_mm) {
  if (votes.empty()) throw core::Error("LRF: a joint without votes");
  Eigen::Vector3d best = votes[0];
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& start : votes) {
    const Eigen::Vector3d m = shift_from(start, votes, bandwidth_mm);
    const double d2 = (m - reference).squaredNorm();
    if (d2 < best_d2) best = m, best_d2 = d2;  // ties: the earlier start
  }
  return best;
}

LrfPrediction predict_lrf(const LrfForest& forest, const datasets::Frame& frame) {
  LrfPrediction p;
  const int J = forest.joint_count;
  p.joints = datasets::JointPositions(J);
  const std::vector<std::uint8_t> mask = segmentation::hand_region(frame, forest.settings.hand_region());
  p.centroid = pose_regression::hand_centroid(frame, mask);
  if (!p.centroid.valid) return p;
  const forest::ProbeRatios ratios = forest.probe_ratios_for(frame.camera);
  const forest::ProbeImage image(frame.depth, mask, static_cast<std::uint16_t>(forest.settings.background_depth_mm), ratios);
  const Eigen::Vector3d rho0 = p.centroid.xyz_mm;
  const latent_tree::LatentTreeModel& ltm = forest.ltm;
  const int V = ltm.vertex_count();
  std::vector<int> stage_of(V, -1);
  const std::vector<int> stages = forest.stage_vertices();
  for (std::size_t s = 0; s < stages.size(); ++s) stage_of[stages[s]] = static_cast<int>(s);

  const std::size_t T = forest.trees.size();
  std::vector<Eigen::Vector3d> votes(static_cast<std::size_t>(J) * T);  // joint-major
  std::vector<Eigen::Vector3d> parent_sum(J, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> estimate(V);
  for (std::size_t t = 0; t < T; ++t) {
    estimate[0] = rho0;
    // Breadth-first numbering: every vertex's parent is estimated before it (Algorithm 2's recursion
    // into both children of every division node, unrolled over the vertex order).
    for (int v = 0; v < V; ++v) {
      const latent_tree::LatentTreeVertex& vx = ltm.vertex(v);
      if (vx.is_leaf()) {
        votes[static_cast<std::size_t>(vx.joint) * T + t] = estimate[v];
        parent_sum[vx.joint] += estimate[vx.parent];
        continue;
      }
      const LrfStage& stage = forest.trees[t].stages[stage_of[v]];
      const pose_regression::FeatureCentre centre =
          pose_regression::feature_centre(frame.camera.xyz_to_uvd(estimate[v]).head<2>(), rho0.z(), ratios);
      const std::int32_t l = stage.table.find_leaf(
          [&](const forest::DepthDifferenceFeature& f) { return pose_regression::centred_depth_difference_mm(f, image, centre); });
      const float* d = stage.division(l);
      for (int c = 0; c < 2; ++c) estimate[vx.children[c]] = estimate[v] + Eigen::Vector3d(d[3 * c], d[3 * c + 1], d[3 * c + 2]);
    }
  }
  for (int j = 0; j < J; ++j) {
    const std::span<const Eigen::Vector3d> jv(votes.data() + static_cast<std::size_t>(j) * T, T);
    p.joints.set(j, mode_nearest(jv, parent_sum[j] / static_cast<double>(T), forest.settings.bandwidth_mm));
  }
  return p;
}

}  // namespace hf::lrf
