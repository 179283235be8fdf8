#include "labeling/bone_segments.hpp"

#include <limits>

namespace hf::labeling {

std::vector<BoneSegment> bone_segments(const hand::HandRig& rig, const hand::RigTransforms& world) {
  std::vector<BoneSegment> out;
  auto pos = [&](int j) { return Eigen::Vector3d(world[j].translation()); };
  for (int d = 0; d < 5; ++d) {
    out.push_back({pos(hand::rig::kWrist), pos(hand::rig::joint(d, 0)), datasets::part_id(datasets::HandPart::kPalm)});
    for (int l = 0; l + 1 < hand::rig::level_count(d); ++l) {
      const int j = hand::rig::joint(d, l);
      out.push_back({pos(j), pos(hand::rig::joint(d, l + 1)), datasets::part_id(hand::part_of_rig_joint(j))});
    }
  }
  if (rig.mesh.vertex_count() > rig.hand_vertex_count) {
    // The forearm's far cap centre is its last vertex, rigidly skinned to the wrist.
    const Eigen::Vector3d far_bind = rig.mesh.vertices_mm.col(rig.mesh.vertex_count() - 1);
    const Eigen::Vector3d far = world[hand::rig::kWrist] * (rig.joints[hand::rig::kWrist].bind_world.inverse() * far_bind);
    out.push_back({pos(hand::rig::kWrist), far, datasets::part_id(datasets::HandPart::kForearm)});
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

}  // namespace hf::labeling
