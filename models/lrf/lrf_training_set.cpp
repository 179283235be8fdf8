#include "models/lrf/lrf_training_set.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "datasets/core/random_stream.hpp"
#include "models/forest/hand_parts/probe_ratios.hpp"
#include "models/pose_regression/hand_centroid.hpp"
#include "models/segmentation/hand_region.hpp"

#include <fmt/format.h>
#include <optional>

namespace hf::lrf {

namespace {
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull, kFnvPrime = 0x100000001b3ull;
std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * kFnvPrime;
  return h;
}

struct ReadFrame {
  bool kept = false, no_hand = false, invalid_joints = false;
  LrfFrame frame;
  std::uint64_t hash = kFnvOffset;
};
}  // namespace

std::size_t LrfTrainingSet::memory_bytes() const {
  std::size_t b = 0;
  for (const auto& f : frames) b += f.image.memory_bytes() + sizeof(LrfFrame) + f.joints_mm.size() * sizeof(double);
  return b;
}

LrfTrainingSet build_lrf_training_set(const datasets::FrameSource& source, const LrfSettings& settings, const std::string& joint_layout,
                                      int subsets, core::Progress* progress) {
  settings.validate("LRF settings");
  if (subsets < 2) throw core::Error(fmt::format("{}: the LRF needs at least 2 training subsets, not {}", source.name(), subsets));
  LrfTrainingSet set;
  set.training_camera = source.camera();
  forest::check_training_camera(set.training_camera, source.name());
  set.joint_layout = joint_layout;
  set.subsets = subsets;
  const std::string source_layout = source.layout().name();
  std::optional<datasets::JointMapping> mapping;
  if (joint_layout != source_layout) mapping = datasets::map_between(source_layout, joint_layout);
  set.joint_count = mapping ? mapping->target_size() : source.layout().size();
  const segmentation::HandRegionSettings region = settings.hand_region();
  const std::size_t n = source.size();
  std::vector<ReadFrame> frames(n);
  core::ParallelFailures failures;
#pragma omp parallel for schedule(dynamic)
  for (std::size_t i = 0; i < n; ++i) {
    failures.run(i, [&] {
      const datasets::Frame f = source.load(i);
      ReadFrame& out = frames[i];
      const datasets::JointPositions joints = mapping ? mapping->apply(f.joints) : f.joints;
      const auto depth = f.depth.depth_mm();
      out.hash = fnv1a(out.hash, depth.data(), depth.size_bytes());
      out.hash = fnv1a(out.hash, joints.xyz_mm.data(), sizeof(double) * joints.xyz_mm.size());
      if (joints.size() != set.joint_count || joints.valid_count() != set.joint_count) {
        out.invalid_joints = true;
        return;
      }
      const std::vector<std::uint8_t> mask = segmentation::hand_region(f, region);
      const pose_regression::HandCentroid rho0 = pose_regression::hand_centroid(f, mask);
      if (!rho0.valid) {
        out.no_hand = true;
        return;
      }
      out.frame.camera = f.camera;
      out.frame.ratios = forest::probe_ratios(f.camera, set.training_camera);
      out.frame.image = forest::ProbeImage(f.depth, mask, static_cast<std::uint16_t>(settings.background_depth_mm), out.frame.ratios);
      out.frame.rho0_mm = rho0.xyz_mm;
      out.frame.joints_mm = joints.xyz_mm;
      core::RandomStream rng = core::RandomStream::derive(settings.seed, 0, core::StreamPurpose::kLrfSubset, i);
      out.frame.subset = static_cast<int>(rng.below(static_cast<std::uint64_t>(subsets)));
      out.kept = true;
    });
    if (progress) progress->tick();
  }
  failures.rethrow();
  set.frames_read = n;
  set.content_fingerprint = kFnvOffset;
  for (ReadFrame& f : frames) {
    set.content_fingerprint = fnv1a(set.content_fingerprint, &f.hash, sizeof f.hash);
    set.frames_without_hand += f.no_hand;
    set.frames_with_invalid_joints += f.invalid_joints;
    if (f.kept) set.frames.push_back(std::move(f.frame));
  }
  return set;
}

}  // namespace hf::lrf
