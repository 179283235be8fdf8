#include "datasets/pose_set.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>

namespace hf::datasets {

void PoseSet::resize(std::size_t frames, int joints) {
  joint_count = joints;
  xyz_mm.assign(frames * joints * 3, 0.0);
  valid.assign(frames * joints, 0);
  frame_ids.assign(frames, "");
  sequences.assign(frames, "");
}

PoseSet concatenate(const std::vector<PoseSet>& parts) {
  PoseSet out;
  if (parts.empty()) return out;
  out.joint_set = parts.front().joint_set;
  out.fingertips_unordered = parts.front().fingertips_unordered;
  out.joint_count = parts.front().joint_count;
  for (const PoseSet& p : parts) {
    if (p.joint_count != out.joint_count || p.joint_set != out.joint_set)
      throw core::Error(fmt::format("cannot join pose sets of joint sets {} ({} joints) and {} ({} joints)", out.joint_set,
                              out.joint_count, p.joint_set, p.joint_count));
    out.xyz_mm.insert(out.xyz_mm.end(), p.xyz_mm.begin(), p.xyz_mm.end());
    out.valid.insert(out.valid.end(), p.valid.begin(), p.valid.end());
    out.frame_ids.insert(out.frame_ids.end(), p.frame_ids.begin(), p.frame_ids.end());
    out.sequences.insert(out.sequences.end(), p.sequences.begin(), p.sequences.end());
  }
  return out;
}

PoseSet select_frames(const PoseSet& poses, std::size_t begin, std::size_t end) {
  if (end > poses.size() || begin >= end)
    throw core::Error(fmt::format("frame range {}:{} does not fit {} frames", begin, end, poses.size()));
  const std::size_t j = poses.joint_count;
  PoseSet out;
  out.joint_set = poses.joint_set;
  out.fingertips_unordered = poses.fingertips_unordered;
  out.joint_count = poses.joint_count;
  out.xyz_mm.assign(poses.xyz_mm.begin() + begin * j * 3, poses.xyz_mm.begin() + end * j * 3);
  out.valid.assign(poses.valid.begin() + begin * j, poses.valid.begin() + end * j);
  out.frame_ids.assign(poses.frame_ids.begin() + begin, poses.frame_ids.begin() + end);
  out.sequences.assign(poses.sequences.begin() + begin, poses.sequences.begin() + end);
  return out;
}

PoseSet map_joints(const PoseSet& poses, const JointMapping& mapping) {
  if (mapping.source_size() != poses.joint_count)
    throw core::Error(fmt::format("joint mapping {} -> {} expects {} joints, the poses have {} ({})", mapping.from(),
                            mapping.to(), mapping.source_size(), poses.joint_count, poses.joint_set));
  PoseSet out;
  out.joint_set = mapping.to();
  out.fingertips_unordered = poses.fingertips_unordered;
  out.resize(poses.size(), mapping.target_size());
  out.frame_ids = poses.frame_ids;
  out.sequences = poses.sequences;
  const int tj = mapping.target_size();
  for (std::size_t f = 0; f < poses.size(); ++f)
    for (int t = 0; t < tj; ++t) {
      const auto& terms = mapping.terms(t);
      if (terms.empty()) continue;
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      bool ok = true;
      for (const auto& [s, w] : terms) {
        ok = ok && poses.is_valid(f, s);
        p += w * poses.joint(f, s);
      }
      if (!ok) continue;
      Eigen::Map<Eigen::Vector3d>(out.xyz_mm.data() + (f * tj + t) * 3) = p;
      out.valid[f * tj + t] = 1;
    }
  return out;
}

}  // namespace hf::datasets
