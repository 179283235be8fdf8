#include "models/hso/silver_energy.hpp"

#include <algorithm>
#include <cmath>

namespace hf::hso {

double silver_child_energy(const ObservedFrame& frame, const Eigen::Vector3d& xyz_mm, double tau1_mm, const SilverSettings& s) {
  if (xyz_mm.z() <= 1.0) return 2.0;  // behind the camera: nothing to project, the worst of both terms
  const Eigen::Vector3d uvd = frame.camera.xyz_to_uvd(xyz_mm);
  const int u = static_cast<int>(std::lround(uvd.x())), v = static_cast<int>(std::lround(uvd.y()));
  if (!frame.on_image(u, v)) return 1.0;
  const std::size_t i = frame.index(u, v);
  const double silhouette = std::min<double>(frame.distance_px[i], s.truncation_px) / s.truncation_px;  // Eq. 3
  if (!frame.silhouette[i]) return silhouette;
  const double delta = xyz_mm.z() - frame.hand_depth_mm[i];  // Eq. 4
  double depth = 0;
  if (delta < -tau1_mm) depth = std::min(1.0, (-delta - tau1_mm) / s.alpha_mm);
  else if (delta > s.tau2_mm) depth = std::min(1.0, (delta - s.tau2_mm) / s.alpha_mm);
  return silhouette + depth;
}

double silver_energy(const ObservedFrame& frame, std::span<const Eigen::Vector3d> children, bool wrist, const SilverSettings& s) {
  const double tau1 = wrist ? s.wrist_tau1_mm : s.tau1_mm;
  double e = 0;
  for (const Eigen::Vector3d& c : children) e += silver_child_energy(frame, c, tau1, s);
  return e;
}

}  // namespace hf::hso
