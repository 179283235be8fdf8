#include "eval/ground_truth.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "eval/community_format.hpp"
#include "eval/frame_source_registry.hpp"
#include "eval/prediction_file.hpp"

#include <fmt/format.h>

namespace hf::eval {

namespace fs = std::filesystem;

PoseSet to_joint_set(const PoseSet& poses, const std::string& to) {
  if (poses.joint_set == to) return poses;
  if (poses.joint_set == "nyu" && to == "nyu14") {
    std::vector<JointMapping::Terms> pick;
    for (int j : nyu_evaluation_joints()) pick.push_back({{j, 1.0}});
    return map_joints(poses, JointMapping("nyu", "nyu14", 36, pick));
  }
  return map_joints(poses, map_between(poses.joint_set, to));
}

PoseSet pose_set_from_frames(const FrameSource& source, const std::string& joint_set) {
  PoseSet out;
  out.joint_set = source.layout().name();
  out.resize(source.size(), source.layout().size());
  Progress progress(fmt::format("reading ground truth of {}", source.name()), source.size());
  for (std::size_t f = 0; f < source.size(); ++f) {
    const Frame frame = source.load(f);
    if (frame.joints.size() != out.joint_count)
      throw Error(fmt::format("{}: frame {} has {} joints, its layout {}", source.name(), f, frame.joints.size(),
                              out.joint_count));
    for (int j = 0; j < out.joint_count; ++j) {
      Eigen::Map<Eigen::Vector3d>(out.xyz_mm.data() + (f * out.joint_count + j) * 3) = frame.joints.xyz_mm.col(j);
      out.valid[f * out.joint_count + j] = frame.joints.valid[j];
    }
    out.frame_ids[f] = frame.id;
    out.sequences[f] = frame.sequence;
    progress.tick();
  }
  progress.finish();
  return to_joint_set(out, joint_set);
}

namespace {
PoseSet read_label_file(const BenchmarkPreset& preset, const fs::path& file) {
  const int joints = benchmark_joints(preset.joint_set).layout.size();
  return pose_set_from_uvd(read_uvd_file(file, joints), preset.camera, preset.joint_set, file.stem().string(), true);
}
}  // namespace

GroundTruth load_ground_truth(const GroundTruthSpec& spec) {
  const BenchmarkPreset& preset = benchmark_preset(spec.dataset);
  if (spec.paths.empty()) throw Error(fmt::format("--gt: no ground truth given for dataset '{}'", spec.dataset));
  GroundTruth gt;
  gt.camera = preset.camera;
  std::vector<PoseSet> parts;
  for (const fs::path& path : spec.paths) {
    if (!fs::exists(path)) throw Error(fmt::format("{}: no such file or folder (--gt)", path.string()));
    if (fs::is_directory(path)) {
      OpenedGroundTruth opened = open_frame_source(spec.dataset, path, spec.split);
      if (opened.source) {
        gt.camera = opened.source->camera();
        parts.push_back(pose_set_from_frames(*opened.source, preset.joint_set));
        gt.sources.push_back(fmt::format("{} loader: {}", spec.dataset, opened.config.dump()));
        gt.notes.insert(gt.notes.end(), opened.notes.begin(), opened.notes.end());
        continue;
      }
      const std::vector<fs::path> files = label_files_under(preset, path);
      if (files.empty())
        throw Error(fmt::format("{}: no {} loader is built in and no test label files were found under it", path.string(),
                                spec.dataset));
      for (const fs::path& f : files) {
        parts.push_back(read_label_file(preset, f));
        gt.sources.push_back(f.string());
      }
    } else if (is_hdf5_file(path)) {
      OpenedGroundTruth opened = open_frame_source("pack", path, "");
      gt.camera = opened.source->camera();
      parts.push_back(pose_set_from_frames(*opened.source, preset.joint_set));
      gt.sources.push_back(fmt::format("dataset pack: {}", path.string()));
    } else {
      parts.push_back(read_label_file(preset, path));
      gt.sources.push_back(path.string());
    }
  }
  gt.poses = concatenate(parts);
  return gt;
}

}  // namespace hf::eval
