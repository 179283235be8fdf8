#include "labeling/bone_segments.hpp"

#include <limits>

namespace hf {

std::vector<BoneSegment> bone_segments(const HandRig& rig, const RigTransforms& world) {
  std::vector<BoneSegment> out;
  auto pos = [&](int j) { return Eigen::Vector3d(world[j].translation()); };
  for (int d = 0; d < 5; ++d) {
    out.push_back({pos(rig::kWrist), pos(rig::joint(d, 0)), part_id(HandPart::kPalm)});
    for (int l = 0; l + 1 < rig::level_count(d); ++l) {
      const int j = rig::joint(d, l);
      out.push_back({pos(j), pos(rig::joint(d, l + 1)), part_id(part_of_rig_joint(j))});
    }
  }
  if (rig.mesh.vertex_count() > rig.hand_vertex_count) {
    // The forearm's far cap centre is its last vertex, rigidly skinned to the wrist.
    const Eigen::Vector3d far_bind = rig.mesh.vertices_mm.col(rig.mesh.vertex_count() - 1);
    const Eigen::Vector3d far = world[rig::kWrist] * (rig.joints[rig::kWrist].bind_world.inverse() * far_bind);
    out.push_back({pos(rig::kWrist), far, part_id(HandPart::kForearm)});
  }
  return out;
}

std::pair<int, double> nearest_segment(const std::vector<BoneSegment>& segments, const Eigen::Vector3d& p) {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Eigen::Vector3d ab = segments[i].b_mm - segments[i].a_mm;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - segments[i].a_mm).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (segments[i].a_mm + t * ab - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<int>(i);
    }
  }
  return {best, std::sqrt(best_d2)};
}

}  // namespace hf
