#include "models/fingertip/plane_removal.hpp"

#include "models/fingertip/surface_normals.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace hf::fingertip {

double FittedPlane::distance_mm(const Eigen::Vector3f& p) const {
  const Eigen::Vector3d& k = coefficients;
  return std::abs(k.x() * p.x() + k.y() * p.y() + k.z() - p.z()) / std::sqrt(k.x() * k.x() + k.y() * k.y() + 1.0);
}

namespace {

// Ordinary least squares for z = a x + b y + c: solve the 3x3 normal equations.
bool fit_plane(const PixelCloud& cloud, const NormalGrid& g, const std::vector<int>& cells, FittedPlane& plane) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (int c : cells) {
    const auto& p = cloud.at((c % g.width) * g.step_px, (c / g.width) * g.step_px);
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    ata += row * row.transpose();
    atb += row * static_cast<double>(p.z());
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success) return false;
  plane.coefficients = ldlt.solve(atb);
  if (!plane.coefficients.allFinite()) return false;
  double ss = 0;
  for (int c : cells) {
    const double d = plane.distance_mm(cloud.at((c % g.width) * g.step_px, (c / g.width) * g.step_px));
    ss += d * d;
  }
  plane.rms_mm = std::sqrt(ss / static_cast<double>(cells.size()));
  return true;
}

}  // namespace

PlaneRemovalResult remove_planes(PixelCloud& cloud, const datasets::Camera& camera, const PlaneSettings& settings) {
  PlaneRemovalResult result;
  if (!settings.enabled) return result;
  const NormalGrid g = compute_normals(cloud, settings);
  const int n = g.width * g.height;
  std::vector<int> region(n, -1);
  int defined_cells = 0;
  for (int c = 0; c < n; ++c) defined_cells += g.defined[c] != 0;
  result.cells_with_normal_fraction = n > 0 ? static_cast<double>(defined_cells) / n : 0.0;
  std::vector<int> stack, cells;
  const float cos_min = static_cast<float>(settings.normal_similarity_min);
  const float max_offset = static_cast<float>(settings.region_max_offset_mm);
  const double cell_area_scale = g.step_px * g.step_px / (camera.fx_px * camera.fy_px) * 1e-6;  // mm^2 -> m^2
  std::vector<int> accepted_region_of_plane;
  int region_count = 0;
  for (int start = 0; start < n; ++start) {
    if (!g.defined[start] || region[start] >= 0) continue;
    const int id = region_count++;
    cells.clear();
    stack.assign(1, start);
    region[start] = id;
    double area_m2 = 0;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      cells.push_back(c);
      const int gu = c % g.width, gv = c / g.width;
      const Eigen::Vector3f& pc = cloud.at(gu * g.step_px, gv * g.step_px);
      const float d = pc.z();
      area_m2 += d * d * cell_area_scale;
      const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& o : nb) {
        const int u = gu + o[0], v = gv + o[1];
        if (u < 0 || v < 0 || u >= g.width || v >= g.height) continue;
        const int k = g.index(u, v);
        if (!g.defined[k] || region[k] >= 0) continue;
        if (g.normal[k].dot(g.normal[c]) < cos_min) continue;
        // Off the tangent plane: a parallel surface in front (a palm on a wall) is another region.
        if (std::abs(g.normal[c].dot(cloud.at(u * g.step_px, v * g.step_px) - pc)) > max_offset) continue;
        region[k] = id;
        stack.push_back(k);
      }
    }
    if (cells.size() >= 2) ++result.regions_grown;
    result.largest_region_m2 = std::max(result.largest_region_m2, area_m2);
    if (area_m2 < settings.min_plane_area_m2) continue;
    FittedPlane plane;
    plane.area_m2 = area_m2;
    if (!fit_plane(cloud, g, cells, plane) || plane.rms_mm > settings.max_fit_rms_mm) continue;
    result.planes.push_back(plane);
    accepted_region_of_plane.push_back(id);
  }
  if (result.planes.empty()) return result;

  // A pixel goes with a plane when it lies near it and its grid cell belongs to the plane's region,
  // or has no normal of its own (depth edges) and touches that region. Pixels of other surfaces
  // (a fingertip resting on the table) keep their own regions and stay.
  for (int v = 0; v < cloud.height_px; ++v)
    for (int u = 0; u < cloud.width_px; ++u) {
      if (!cloud.ok(u, v)) continue;
      // Nearest grid cell (grid points sit at multiples of the step).
      const int cu = std::min((u + g.step_px / 2) / g.step_px, g.width - 1);
      const int cv = std::min((v + g.step_px / 2) / g.step_px, g.height - 1);
      const int own = region[g.index(cu, cv)];
      for (std::size_t p = 0; p < result.planes.size(); ++p) {
        const int rid = accepted_region_of_plane[p];
        bool belongs = own == rid;
        if (!belongs && (own < 0 || !g.defined[g.index(cu, cv)])) {
          for (int dv = -1; dv <= 1 && !belongs; ++dv)
            for (int du = -1; du <= 1 && !belongs; ++du) {
              const int a = cu + du, b = cv + dv;
              if (a >= 0 && b >= 0 && a < g.width && b < g.height && region[g.index(a, b)] == rid) belongs = true;
            }
        }
        if (!belongs || result.planes[p].distance_mm(cloud.at(u, v)) > settings.removal_distance_mm) continue;
        cloud.valid[cloud.index(u, v)] = 0;
        ++result.planes[p].removed_pixels;
        ++result.removed_pixels;
        break;
      }
    }
  return result;
}

}  // namespace hf::fingertip
