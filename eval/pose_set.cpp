#include "eval/pose_set.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>

namespace hf::eval {

void PoseSet::resize(std::size_t frames, int joints) {
  joint_count = joints;
  xyz_mm.assign(frames * joints * 3, 0.0);
  valid.assign(frames * joints, 0);
  frame_ids.assign(frames, "");
  sequences.assign(frames, "");
}

std::string sequence_of_frame_name(const std::string& frame_name, const std::string& fallback) {
  const std::string parent = std::filesystem::path(frame_name).parent_path().filename().string();
  return parent.empty() || parent == "." ? fallback : parent;
}

PoseSet pose_set_from_uvd(const UvdTable& table, const Camera& camera, const std::string& joint_set,
                          const std::string& fallback_sequence, bool depth_must_be_positive) {
  PoseSet out;
  out.joint_set = joint_set;
  out.resize(table.size(), table.joint_count);
  for (std::size_t f = 0; f < table.size(); ++f) {
    const double* uvd = table.frame(f);
    for (int j = 0; j < table.joint_count; ++j) {
      const Eigen::Vector3d p(uvd[3 * j], uvd[3 * j + 1], uvd[3 * j + 2]);
      const bool ok = p.allFinite() && (!depth_must_be_positive || p.z() > 0);
      if (!ok) continue;
      Eigen::Map<Eigen::Vector3d>(out.xyz_mm.data() + (f * table.joint_count + j) * 3) = camera.uvd_to_xyz(p);
      out.valid[f * table.joint_count + j] = 1;
    }
    out.frame_ids[f] = table.frame_names[f];
    out.sequences[f] = sequence_of_frame_name(table.frame_names[f], fallback_sequence);
  }
  return out;
}

PoseSet concatenate(const std::vector<PoseSet>& parts) {
  PoseSet out;
  if (parts.empty()) return out;
  out.joint_set = parts.front().joint_set;
  out.fingertips_unordered = parts.front().fingertips_unordered;
  out.joint_count = parts.front().joint_count;
  for (const PoseSet& p : parts) {
    if (p.joint_count != out.joint_count || p.joint_set != out.joint_set)
      throw Error(fmt::format("cannot join pose sets of joint sets {} ({} joints) and {} ({} joints)", out.joint_set,
                              out.joint_count, p.joint_set, p.joint_count));
    out.xyz_mm.insert(out.xyz_mm.end(), p.xyz_mm.begin(), p.xyz_mm.end());
    out.valid.insert(out.valid.end(), p.valid.begin(), p.valid.end());
    out.frame_ids.insert(out.frame_ids.end(), p.frame_ids.begin(), p.frame_ids.end());
    out.sequences.insert(out.sequences.end(), p.sequences.begin(), p.sequences.end());
  }
  return out;
}

PoseSet select_frames(const PoseSet& poses, const FrameRange& range) {
  if (range.end > poses.size() || range.begin >= range.end)
    throw Error(fmt::format("frame range {} does not fit {} frames", range.to_string(), poses.size()));
  const std::size_t j = poses.joint_count;
  PoseSet out;
  out.joint_set = poses.joint_set;
  out.fingertips_unordered = poses.fingertips_unordered;
  out.joint_count = poses.joint_count;
  out.xyz_mm.assign(poses.xyz_mm.begin() + range.begin * j * 3, poses.xyz_mm.begin() + range.end * j * 3);
  out.valid.assign(poses.valid.begin() + range.begin * j, poses.valid.begin() + range.end * j);
  out.frame_ids.assign(poses.frame_ids.begin() + range.begin, poses.frame_ids.begin() + range.end);
  out.sequences.assign(poses.sequences.begin() + range.begin, poses.sequences.begin() + range.end);
  return out;
}

PoseSet map_joints(const PoseSet& poses, const JointMapping& mapping) {
  if (mapping.source_size() != poses.joint_count)
    throw Error(fmt::format("joint mapping {} -> {} expects {} joints, the poses have {} ({})", mapping.from(),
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

}  // namespace hf::eval
