#include "models/forest/hand_parts/hand_segmentation.hpp"

namespace hf::forest {

std::vector<std::uint8_t> segment_hand(const datasets::Frame& frame, const HandSegmentation& s) {
  const datasets::DepthImage& d = frame.depth;
  std::vector<std::uint8_t> mask(d.size(), 0);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  int n = 0;
  for (int j = 0; j < frame.joints.size(); ++j)
    if (frame.joints.valid[j]) centre += frame.joints.xyz_mm.col(j), ++n;
  if (s.radius_mm > 0 && n == 0) return mask;
  if (n > 0) centre /= n;
  const double r2 = s.radius_mm * s.radius_mm;
  for (int v = 0; v < d.height(); ++v)
    for (int u = 0; u < d.width(); ++u) {
      if (!d.valid(u, v)) continue;
      if (s.radius_mm > 0) {
        const Eigen::Vector3d p = frame.camera.uvd_to_xyz(Eigen::Vector3d(u, v, d.depth_mm(u, v)));
        if ((p - centre).squaredNorm() > r2) continue;
      }
      mask[static_cast<std::size_t>(v) * d.width() + u] = 1;
    }
  return mask;
}

}  // namespace hf::forest
