#include "models/segmentation/hand_region.hpp"

#include "datasets/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <numeric>

namespace hf::segmentation {

namespace {
struct StrategyName {
  HandRegionStrategy strategy;
  const char* name;
};
constexpr StrategyName kStrategies[] = {{HandRegionStrategy::kAllValid, "all-valid"},
                                        {HandRegionStrategy::kJointRadius, "joint-radius"},
                                        {HandRegionStrategy::kNearestComponent, "nearest-component"},
                                        {HandRegionStrategy::kBottomEdge, "bottom-edge"}};

Eigen::Vector3d xyz(const datasets::Frame& f, int u, int v) {
  return f.camera.uvd_to_xyz(Eigen::Vector3d(u, v, f.depth.depth_mm(u, v)));
}

std::vector<std::uint8_t> all_valid(const datasets::DepthImage& d) {
  std::vector<std::uint8_t> mask(d.size(), 0);
  for (std::size_t p = 0; p < d.size(); ++p) mask[p] = d.valid_mask()[p] ? 1 : 0;
  return mask;
}

std::vector<std::uint8_t> joint_radius(const datasets::Frame& frame, double radius_mm) {
  const datasets::DepthImage& d = frame.depth;
  std::vector<std::uint8_t> mask(d.size(), 0);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  int n = 0;
  for (int j = 0; j < frame.joints.size(); ++j)
    if (frame.joints.valid[j]) centre += frame.joints.xyz_mm.col(j), ++n;
  if (n == 0) return mask;
  centre /= n;
  const double r2 = radius_mm * radius_mm;
  for (int v = 0; v < d.height(); ++v)
    for (int u = 0; u < d.width(); ++u)
      if (d.valid(u, v) && (xyz(frame, u, v) - centre).squaredNorm() <= r2) mask[static_cast<std::size_t>(v) * d.width() + u] = 1;
  return mask;
}

// The 4-connected component of `seeds` under the depth-step rule, among pixels `allowed` admits
// and `taken` has not claimed; marks them in `taken` and returns them in breadth-first order with
// their breadth-first distance from the seeds.
template <typename Allowed>
std::vector<std::pair<int, int>> grow(const datasets::DepthImage& d, const std::vector<int>& seeds, double step_mm,
                                      Allowed allowed, std::vector<std::uint8_t>& taken) {
  const int w = d.width(), h = d.height();
  std::vector<std::pair<int, int>> out;  // (pixel, distance)
  std::deque<std::pair<int, int>> queue;
  for (const int s : seeds)
    if (!taken[s] && allowed(s)) taken[s] = 1, queue.emplace_back(s, 0);
  while (!queue.empty()) {
    const auto [p, dist] = queue.front();
    queue.pop_front();
    out.emplace_back(p, dist);
    const int u = p % w, v = p / w;
    const float dp = d.depth_mm(u, v);
    const int nu[4] = {u - 1, u + 1, u, u}, nv[4] = {v, v, v - 1, v + 1};
    for (int k = 0; k < 4; ++k) {
      if (nu[k] < 0 || nv[k] < 0 || nu[k] >= w || nv[k] >= h) continue;
      const int q = nv[k] * w + nu[k];
      if (taken[q] || !d.valid(nu[k], nv[k]) || !allowed(q) || std::fabs(d.depth_mm(nu[k], nv[k]) - dp) >= step_mm) continue;
      taken[q] = 1;
      queue.emplace_back(q, dist + 1);
    }
  }
  return out;
}

void keep_within(const datasets::Frame& f, const std::vector<std::pair<int, int>>& region, const Eigen::Vector3d& centre,
                 double radius_mm, std::vector<std::uint8_t>& mask) {
  const int w = f.depth.width();
  const double r2 = radius_mm * radius_mm;
  for (const auto& [p, dist] : region)
    if ((xyz(f, p % w, p / w) - centre).squaredNorm() <= r2) mask[p] = 1;
}

std::vector<std::uint8_t> nearest_component(const datasets::Frame& f, const HandRegionSettings& s) {
  const datasets::DepthImage& d = f.depth;
  std::vector<int> order;
  for (std::size_t p = 0; p < d.size(); ++p)
    if (d.valid_mask()[p]) order.push_back(static_cast<int>(p));
  // Nearest first; ties in image order, so the result never depends on the sort's stability.
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const float da = d.depth_mm()[a], db = d.depth_mm()[b];
    return da != db ? da < db : a < b;
  });
  std::vector<std::uint8_t> taken(d.size(), 0), mask(d.size(), 0);
  for (const int seed : order) {
    if (taken[seed]) continue;
    const float limit = d.depth_mm()[seed] + static_cast<float>(s.depth_extent_mm);
    const auto region = grow(d, {seed}, s.depth_step_mm, [&](int q) { return d.depth_mm()[q] <= limit; }, taken);
    if (static_cast<int>(region.size()) < s.min_component_px) continue;
    keep_within(f, region, xyz(f, seed % d.width(), seed / d.width()), s.radius_mm, mask);
    break;
  }
  return mask;
}

std::vector<std::uint8_t> bottom_edge(const datasets::Frame& f, const HandRegionSettings& s) {
  const datasets::DepthImage& d = f.depth;
  const int w = d.width(), h = d.height();
  std::vector<std::uint8_t> taken(d.size(), 0), mask(d.size(), 0);
  std::vector<std::pair<int, int>> best;
  double best_depth = 0;
  for (int v = std::max(0, h - s.bottom_rows); v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int p = v * w + u;
      if (taken[p] || !d.valid(u, v)) continue;
      // Every valid pixel of the bottom rows connected to this one seeds the same component.
      const auto region = grow(d, {p}, s.depth_step_mm, [](int) { return true; }, taken);
      if (static_cast<int>(region.size()) < s.min_component_px) continue;
      double sum = 0;
      for (const auto& [q, dist] : region) sum += d.depth_mm()[q];
      const double mean = sum / static_cast<double>(region.size());
      if (best.empty() || mean < best_depth) best = region, best_depth = mean;
    }
  if (best.empty()) return mask;
  // Geodesic distances from the component's own bottom-row pixels, then the farthest pixel.
  std::vector<int> seeds;
  for (const auto& [q, dist] : best)
    if (q / w >= h - s.bottom_rows) seeds.push_back(q);
  std::vector<std::uint8_t> member(d.size(), 0), again(d.size(), 0);
  for (const auto& [q, dist] : best) member[q] = 1;
  const auto walked = grow(d, seeds, s.depth_step_mm, [&](int q) { return member[q] != 0; }, again);
  int far = walked.front().first, far_dist = -1;
  for (const auto& [q, dist] : walked)
    if (dist > far_dist) far = q, far_dist = dist;
  keep_within(f, walked, xyz(f, far % w, far / w), s.radius_mm, mask);
  return mask;
}
}  // namespace

HandRegionStrategy hand_region_strategy(const std::string& name) {
  for (const StrategyName& s : kStrategies)
    if (name == s.name) return s.strategy;
  throw core::Error(fmt::format("unknown hand segmentation '{}' (known: {})", name, fmt::join(hand_region_strategy_names(), ", ")));
}

std::string to_string(HandRegionStrategy strategy) {
  for (const StrategyName& s : kStrategies)
    if (strategy == s.strategy) return s.name;
  return "?";
}

std::vector<std::string> hand_region_strategy_names() {
  std::vector<std::string> names;
  for (const StrategyName& s : kStrategies) names.emplace_back(s.name);
  return names;
}

void HandRegionSettings::check(const std::string& who) const {
  auto require = [&](bool ok, const char* name, const char* range, double value) {
    if (!ok) throw core::Error(fmt::format("{}: {} must be {}, not {}", who, name, range, value));
  };
  require(std::isfinite(radius_mm) && radius_mm > 0 && radius_mm <= 2000, "segmentation radius_mm", "in (0, 2000]", radius_mm);
  require(std::isfinite(depth_step_mm) && depth_step_mm > 0 && depth_step_mm <= 500, "segmentation depth_step_mm",
          "in (0, 500]", depth_step_mm);
  require(std::isfinite(depth_extent_mm) && depth_extent_mm > 0 && depth_extent_mm <= 5000, "segmentation depth_extent_mm",
          "in (0, 5000]", depth_extent_mm);
  require(min_component_px >= 1 && min_component_px <= 1000000, "segmentation min_component_px", "in [1, 1000000]",
          min_component_px);
  require(bottom_rows >= 1 && bottom_rows <= 100, "segmentation bottom_rows", "in [1, 100]", bottom_rows);
}

std::vector<std::uint8_t> hand_region(const datasets::Frame& frame, const HandRegionSettings& s) {
  switch (s.strategy) {
    case HandRegionStrategy::kAllValid: return all_valid(frame.depth);
    case HandRegionStrategy::kJointRadius: return joint_radius(frame, s.radius_mm);
    case HandRegionStrategy::kNearestComponent: return nearest_component(frame, s);
    case HandRegionStrategy::kBottomEdge: return bottom_edge(frame, s);
  }
  return all_valid(frame.depth);
}

RegionScore score_region(const std::vector<std::uint8_t>& mask, const std::vector<std::uint8_t>& hand_mask) {
  if (mask.size() != hand_mask.size())
    throw core::Error(fmt::format("segmentation score: a mask of {} pixels against {} reference pixels", mask.size(), hand_mask.size()));
  RegionScore r;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    r.kept += mask[p] != 0;
    r.hand += hand_mask[p] != 0;
    r.kept_hand += mask[p] != 0 && hand_mask[p] != 0;
  }
  return r;
}

}  // namespace hf::segmentation
