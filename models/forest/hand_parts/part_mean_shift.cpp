#include "models/forest/hand_parts/part_mean_shift.hpp"

#include "datasets/hand_parts.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hf::forest {

namespace {
struct WeightedPoint {
  Eigen::Vector3d xyz_mm;
  double weight;
};

// One mean-shift ascent; returns the mode and its (unnormalised) density.
std::pair<Eigen::Vector3d, double> ascend(const std::vector<WeightedPoint>& pts, Eigen::Vector3d x,
                                          const MeanShiftSettings& s) {
  const double inv_b2 = 1.0 / (s.bandwidth_mm * s.bandwidth_mm);
  double density = 0;
  for (int it = 0; it < s.max_iterations; ++it) {
    Eigen::Vector3d num = Eigen::Vector3d::Zero();
    double den = 0;
    for (const auto& p : pts) {
      const double k = p.weight * std::exp(-(p.xyz_mm - x).squaredNorm() * inv_b2);
      num += k * p.xyz_mm;
      den += k;
    }
    density = den;
    if (den <= 0) break;
    const Eigen::Vector3d next = num / den;
    const double step = (next - x).norm();
    x = next;
    if (step < s.tolerance_mm) break;
  }
  density = 0;
  for (const auto& p : pts) density += p.weight * std::exp(-(p.xyz_mm - x).squaredNorm() * inv_b2);
  return {x, density};
}
}  // namespace

PartCentres part_modes(const FrameLabelling& labels, const datasets::Frame& frame, const MeanShiftSettings& settings) {
  PartCentres out;
  const int C = labels.class_count;
  std::vector<Eigen::Vector3d> xyz(labels.pixel.size());
  for (std::size_t i = 0; i < labels.pixel.size(); ++i) {
    const int x = static_cast<int>(labels.pixel[i] % labels.width_px), y = static_cast<int>(labels.pixel[i] / labels.width_px);
    xyz[i] = frame.camera.uvd_to_xyz(Eigen::Vector3d(x, y, frame.depth.depth_mm(x, y)));
  }
  for (int c = 0; c < std::min(C, datasets::kLabelledPartCount); ++c) {
    std::vector<WeightedPoint> pts;
    for (std::size_t i = 0; i < xyz.size(); ++i) {
      const double p = labels.posterior[i * C + c];
      if (p >= settings.min_probability) pts.push_back({xyz[i], p * xyz[i].z() * xyz[i].z() * 1e-6});
    }
    if (pts.empty()) continue;
    std::vector<std::size_t> order(pts.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pts[a].weight > pts[b].weight; });
    const int seeds = std::max(1, std::min<int>(settings.seeds, static_cast<int>(pts.size())));
    double best = -1;
    for (int k = 0; k < seeds; ++k) {
      const std::size_t start = order[k * (pts.size() - 1) / std::max(1, seeds - 1)];
      const auto [mode, density] = ascend(pts, pts[start].xyz_mm, settings);
      if (density > best) best = density, out.xyz_mm.col(c) = mode;
    }
    out.valid[c] = 1;
  }
  return out;
}

}  // namespace hf::forest
