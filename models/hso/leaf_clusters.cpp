#include "models/hso/leaf_clusters.hpp"

#include "datasets/core/error.hpp"
#include "models/hso/quaternion_average.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hf::hso {

namespace {
double squared_distance(const float* a, const double* b, int d) {
  double s = 0;
  for (int k = 0; k < d; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

std::vector<double> shift_to_mode(std::span<const float> zeta, std::size_t n, int dz, std::size_t start, const LeafClustering& s) {
  std::vector<double> x(zeta.begin() + static_cast<std::ptrdiff_t>(start * dz), zeta.begin() + static_cast<std::ptrdiff_t>((start + 1) * dz));
  const double inv_b2 = 1.0 / (s.bandwidth_mm * s.bandwidth_mm);
  std::vector<double> next(static_cast<std::size_t>(dz));
  for (int it = 0; it < s.max_iterations; ++it) {
    std::fill(next.begin(), next.end(), 0.0);
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const float* z = zeta.data() + i * dz;
      const double k = std::exp(-squared_distance(z, x.data(), dz) * inv_b2);
      total += k;
      for (int d = 0; d < dz; ++d) next[d] += k * z[d];
    }
    double moved = 0;
    for (int d = 0; d < dz; ++d) {
      next[d] /= total;
      moved += (next[d] - x[d]) * (next[d] - x[d]);
    }
    x.swap(next);
    if (moved < 1e-4) break;
  }
  return x;
}

void theta_gaussian(std::span<const float> theta, const std::vector<std::size_t>& members, int dt, bool quaternion, LeafCluster& c) {
  std::vector<std::vector<double>> rows(members.size(), std::vector<double>(static_cast<std::size_t>(dt)));
  for (std::size_t m = 0; m < members.size(); ++m)
    for (int d = 0; d < dt; ++d) rows[m][d] = theta[members[m] * dt + d];
  if (quaternion) {
    std::vector<Eigen::Quaterniond> qs;
    for (const auto& r : rows) qs.emplace_back(r[0], r[1], r[2], r[3]);
    const Eigen::Quaterniond mean = average_quaternions(qs);
    const std::vector<Eigen::Quaterniond> aligned = aligned_to(qs, mean);
    for (std::size_t m = 0; m < rows.size(); ++m) rows[m][0] = aligned[m].w(), rows[m][1] = aligned[m].x(), rows[m][2] = aligned[m].y(), rows[m][3] = aligned[m].z();
  }
  c.theta_mean.assign(static_cast<std::size_t>(dt), 0.f);
  c.theta_std.assign(static_cast<std::size_t>(dt), 0.f);
  for (int d = 0; d < dt; ++d) {
    double sum = 0, sq = 0;
    for (const auto& r : rows) sum += r[d], sq += r[d] * r[d];
    const double mean = sum / static_cast<double>(rows.size());
    c.theta_mean[d] = static_cast<float>(mean);
    c.theta_std[d] = static_cast<float>(std::sqrt(std::max(0.0, sq / static_cast<double>(rows.size()) - mean * mean)));
  }
  if (quaternion) {
    const Eigen::Quaterniond mean = average_quaternions(std::vector<Eigen::Quaterniond>{
        Eigen::Quaterniond(c.theta_mean[0], c.theta_mean[1], c.theta_mean[2], c.theta_mean[3])});
    c.theta_mean[0] = static_cast<float>(mean.w()), c.theta_mean[1] = static_cast<float>(mean.x());
    c.theta_mean[2] = static_cast<float>(mean.y()), c.theta_mean[3] = static_cast<float>(mean.z());
  }
}
}  // namespace

std::vector<LeafCluster> cluster_leaf(std::span<const float> zeta, std::span<const float> theta, int dz, int dt, bool quaternion,
                                      const LeafClustering& s) {
  const std::size_t n = dz > 0 ? zeta.size() / static_cast<std::size_t>(dz) : 0;
  if (n == 0 || zeta.size() != n * dz || theta.size() != n * dt || (quaternion && dt < 4))
    throw core::Error("leaf clustering: offsets and partial poses of different sample counts");
  // 1. Modes from evenly spread seeds; a mode within a bandwidth of an earlier one merges into it.
  const std::size_t seeds = std::min<std::size_t>(n, static_cast<std::size_t>(s.seeds));
  std::vector<std::vector<double>> modes;
  const double merge2 = s.bandwidth_mm * s.bandwidth_mm;
  for (std::size_t k = 0; k < seeds; ++k) {
    std::vector<double> m = shift_to_mode(zeta, n, dz, k * n / seeds, s);
    bool merged = false;
    for (const auto& o : modes) {
      double d2 = 0;
      for (int d = 0; d < dz; ++d) d2 += (m[d] - o[d]) * (m[d] - o[d]);
      if (d2 < merge2) merged = true;
      if (merged) break;
    }
    if (!merged) modes.push_back(std::move(m));
  }
  // 2. Every sample joins its nearest mode.
  std::vector<std::vector<std::size_t>> members(modes.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t best = 0;
    double best_d2 = squared_distance(zeta.data() + i * dz, modes[0].data(), dz);
    for (std::size_t m = 1; m < modes.size(); ++m) {
      const double d2 = squared_distance(zeta.data() + i * dz, modes[m].data(), dz);
      if (d2 < best_d2) best = m, best_d2 = d2;
    }
    members[best].push_back(i);
  }
  // 3. The largest clusters, their ζ means and θ Gaussians.
  std::vector<std::size_t> order(modes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return members[a].size() > members[b].size(); });
  std::size_t kept_samples = 0;
  std::vector<LeafCluster> out;
  for (std::size_t r = 0; r < order.size() && static_cast<int>(out.size()) < s.max_clusters; ++r) {
    const auto& mem = members[order[r]];
    if (mem.empty()) continue;
    LeafCluster c;
    c.weight = static_cast<float>(mem.size());
    c.zeta_mm.assign(static_cast<std::size_t>(dz), 0.f);
    for (int d = 0; d < dz; ++d) {
      double sum = 0;
      for (std::size_t i : mem) sum += zeta[i * dz + d];
      c.zeta_mm[d] = static_cast<float>(sum / static_cast<double>(mem.size()));
    }
    theta_gaussian(theta, mem, dt, quaternion, c);
    kept_samples += mem.size();
    out.push_back(std::move(c));
  }
  for (LeafCluster& c : out) c.weight /= static_cast<float>(kept_samples);
  return out;
}

}  // namespace hf::hso
