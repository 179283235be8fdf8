#include "datasets/ground_truth.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/community_format.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/progress.hpp"
#include "datasets/dataset_registry.hpp"
#include "datasets/hdf5_signature.hpp"

#include <fmt/format.h>

namespace hf::datasets {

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
  core::Progress progress(fmt::format("reading ground truth of {}", source.name()), source.size());
  for (std::size_t f = 0; f < source.size(); ++f) {
    const Frame frame = source.load(f);
    if (frame.joints.size() != out.joint_count)
      throw core::Error(fmt::format("{}: frame {} has {} joints, its layout {}", source.name(), f, frame.joints.size(),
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

// The dataset's row, which must name the joint set its label files hold.
const DatasetEntry& labelled_dataset(const std::string& name) {
  const DatasetEntry& entry = dataset_entry(name);
  if (entry.label_joint_set.empty()) {
    std::vector<std::string> labelled;
    for (const std::string& n : dataset_names())
      if (!dataset_entry(n).label_joint_set.empty()) labelled.push_back(n);
    throw core::Error(fmt::format("dataset '{}' has no community-format label joint set (ground truth is read for {})", name,
                            fmt::join(labelled, ", ")));
  }
  return entry;
}

PoseSet read_label_file(const DatasetEntry& dataset, const fs::path& file) {
  if (!dataset.camera)
    throw core::Error(fmt::format("{}: dataset '{}' reads its ground truth from dataset packs (the camera is in the pack), "
                                  "not from a text label file",
                                  file.string(), dataset.name));
  const int joints = benchmark_joints(dataset.label_joint_set).layout.size();
  return pose_set_from_uvd(read_uvd_file(file, joints), *dataset.camera, dataset.label_joint_set,
                           file.stem().string(), true);
}

}  // namespace

GroundTruth load_ground_truth(const GroundTruthSpec& spec) {
  const DatasetEntry& dataset = labelled_dataset(spec.dataset);
  if (spec.paths.empty()) throw core::Error(fmt::format("--gt: no ground truth given for dataset '{}'", spec.dataset));
  GroundTruth gt;
  if (dataset.camera) gt.camera = *dataset.camera;
  std::vector<PoseSet> parts;
  std::optional<Camera> read_camera;  // the camera of the first path that carries one
  const auto agree = [&](const Camera& c, const fs::path& path) {
    if (!read_camera) {
      read_camera = c;
    } else if (c.fx_px != read_camera->fx_px || c.fy_px != read_camera->fy_px || c.cx_px != read_camera->cx_px ||
               c.cy_px != read_camera->cy_px || c.width_px != read_camera->width_px || c.height_px != read_camera->height_px) {
      throw core::Error(fmt::format("{}: camera {} (fx {} px) differs from the earlier ground truth's {} (fx {} px); "
                                    "score each camera's frames in their own run",
                                    path.string(), c.name, c.fx_px, read_camera->name, read_camera->fx_px));
    }
    gt.camera = c;
  };
  for (const fs::path& path : spec.paths) {
    if (!fs::exists(path)) throw core::Error(fmt::format("{}: no such file or folder (--gt)", path.string()));
    if (fs::is_directory(path)) {
      DatasetOptions options;
      options.split = spec.split;
      options.labels_only = true;  // evaluation needs the labels, not the depth images
      const OpenedDataset opened = open_dataset(spec.dataset, path, options);
      agree(opened.source->camera(), path);
      parts.push_back(pose_set_from_frames(*opened.source, dataset.label_joint_set));
      gt.sources.push_back(fmt::format("{} loader: {}", spec.dataset, opened.config.dump()));
      gt.notes.insert(gt.notes.end(), opened.notes.begin(), opened.notes.end());
    } else if (is_hdf5_file(path)) {
      const OpenedDataset opened = open_dataset("pack", path);
      agree(opened.source->camera(), path);
      parts.push_back(pose_set_from_frames(*opened.source, dataset.label_joint_set));
      gt.sources.push_back(fmt::format("dataset pack: {}", path.string()));
    } else {
      parts.push_back(read_label_file(dataset, path));
      agree(*dataset.camera, path);
      gt.sources.push_back(path.string());
    }
  }
  for (const PoseSet& part : parts) gt.part_frame_counts.push_back(part.size());
  gt.poses = concatenate(parts);
  return gt;
}

std::optional<DepthImage> ground_truth_depth(const GroundTruthSpec& spec, const GroundTruth& gt, std::size_t index) {
  if (gt.part_frame_counts.size() != spec.paths.size())
    throw core::Error(fmt::format("ground truth of {} paths read from {} parts", spec.paths.size(), gt.part_frame_counts.size()));
  for (std::size_t k = 0; k < spec.paths.size(); ++k) {
    if (index >= gt.part_frame_counts[k]) {
      index -= gt.part_frame_counts[k];
      continue;
    }
    const fs::path& path = spec.paths[k];
    if (fs::is_directory(path)) {
      DatasetOptions options;
      options.split = spec.split;
      return open_dataset(spec.dataset, path, options).source->load(index).depth;
    }
    if (is_hdf5_file(path)) return open_dataset("pack", path).source->load(index).depth;
    return std::nullopt;
  }
  throw core::Error(fmt::format("ground truth frame {} is past the last of {} frames", index, gt.poses.size()));
}

}  // namespace hf::datasets
