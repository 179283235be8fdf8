#include "models/hso/hso_training_set.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "datasets/core/random_stream.hpp"
#include "models/forest/hand_parts/probe_ratios.hpp"
#include "models/pose_regression/hand_centroid.hpp"
#include "models/segmentation/hand_region.hpp"

#include <fmt/format.h>

namespace hf::hso {

namespace {
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull, kFnvPrime = 0x100000001b3ull;
std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * kFnvPrime;
  return h;
}

struct FrameSamples {
  bool kept = false, no_hand = false, no_pose = false;
  forest::ProbeImage image;
  std::array<PartialPoseSamples, kPartialPoseCount> partial;
  std::uint64_t hash = kFnvOffset;
};

void partial_pose_samples(int p, const datasets::Camera& camera, const hand::RigTransforms& world, const hand::HandPose& pose,
                          const Eigen::Vector3d& centroid, const HsoSettings& s, std::size_t frame, forest::ProbeRatios ratios,
                          PartialPoseSamples& out) {
  const PartialPoseInfo& info = partial_poses()[p];
  const Eigen::Vector3d pl = info.evaluation_joint < 0 ? centroid : Eigen::Vector3d(world[info.evaluation_joint].translation());
  const Eigen::Vector3d uvd = camera.xyz_to_uvd(pl);
  core::RandomStream rng = core::RandomStream::derive(s.seed, static_cast<std::uint64_t>(p), core::StreamPurpose::kPixelSampling, frame);
  for (int k = 0; k < s.samples_per_image; ++k) {
    Eigen::Vector3d jittered = uvd;
    if (k > 0) jittered.x() += rng.uniform(-s.jitter_px, s.jitter_px), jittered.y() += rng.uniform(-s.jitter_px, s.jitter_px);
    const Eigen::Vector3d pl_moved = camera.uvd_to_xyz(jittered);
    out.centre.push_back(pose_regression::feature_centre(jittered.head<2>(), pl.z(), ratios));
    for (int c : info.children)
      for (int a = 0; a < 3; ++a) out.zeta_mm.push_back(static_cast<float>(world[c].translation()[a] - pl_moved[a]));
    const auto th = theta_of(p, pose, pl_moved);
    for (int d = 0; d < info.theta_dims; ++d) out.theta.push_back(static_cast<float>(th[d]));
  }
}
}  // namespace

std::size_t HsoTrainingSet::memory_bytes() const {
  std::size_t b = 0;
  for (const auto& im : images) b += im.memory_bytes() + sizeof(forest::ProbeImage);
  for (const auto& p : partial)
    b += 4 * (p.first_sample.size() + p.image_of.size() + p.zeta_mm.size() + p.theta.size()) + p.centre.size() * sizeof(pose_regression::FeatureCentre);
  return b;
}

HsoTrainingSet build_hso_training_set(const datasets::FrameSource& source, const std::vector<std::optional<hand::HandPose>>& label_poses,
                                      const hand::HandKinematics& kinematics, const HsoSettings& settings, core::Progress* progress) {
  settings.validate("HSO settings");
  if (label_poses.size() != source.size())
    throw core::Error(fmt::format("{}: {} label poses for {} frames", source.name(), label_poses.size(), source.size()));
  HsoTrainingSet set;
  set.training_camera = source.camera();
  forest::check_training_camera(set.training_camera, source.name());
  const segmentation::HandRegionSettings region = settings.hand_region();
  const std::size_t n = source.size();
  std::vector<FrameSamples> frames(n);
  core::ParallelFailures failures;
#pragma omp parallel for schedule(dynamic)
  for (std::size_t i = 0; i < n; ++i) {
    failures.run(i, [&] {
      FrameSamples& out = frames[i];
      if (!label_poses[i]) {
        out.no_pose = true;
        return;
      }
      const datasets::Frame f = source.load(i);
      const hand::HandPose& pose = *label_poses[i];
      const auto depth = f.depth.depth_mm();
      out.hash = fnv1a(out.hash, depth.data(), depth.size_bytes());
      const auto params = pose.to_vector();
      out.hash = fnv1a(out.hash, params.data(), sizeof(double) * params.size());
      const std::vector<std::uint8_t> mask = segmentation::hand_region(f, region);
      const pose_regression::HandCentroid centroid = pose_regression::hand_centroid(f, mask);
      if (!centroid.valid) {
        out.no_hand = true;
        return;
      }
      const forest::ProbeRatios ratios = forest::probe_ratios(f.camera, set.training_camera);
      out.image = forest::ProbeImage(f.depth, mask, static_cast<std::uint16_t>(settings.background_depth_mm), ratios);
      const hand::RigTransforms world = kinematics.forward(pose);
      for (int p = 0; p < kPartialPoseCount; ++p)
        partial_pose_samples(p, f.camera, world, pose, centroid.xyz_mm, settings, i, ratios, out.partial[p]);
      out.kept = true;
    });
    if (progress) progress->tick();
  }
  failures.rethrow();

  set.frames_read = n;
  set.content_fingerprint = kFnvOffset;
  for (int p = 0; p < kPartialPoseCount; ++p) {
    set.partial[p].zeta_dims = partial_poses()[p].zeta_dims();
    set.partial[p].theta_dims = partial_poses()[p].theta_dims;
    set.partial[p].first_sample.push_back(0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    FrameSamples& f = frames[i];
    set.content_fingerprint = fnv1a(set.content_fingerprint, &f.hash, sizeof f.hash);
    set.frames_without_hand += f.no_hand;
    set.frames_without_pose += f.no_pose;
    if (!f.kept) continue;
    const auto image = static_cast<std::uint32_t>(set.images.size());
    for (int p = 0; p < kPartialPoseCount; ++p) {
      PartialPoseSamples& to = set.partial[p];
      const PartialPoseSamples& from = f.partial[p];
      to.image_of.insert(to.image_of.end(), from.centre.size(), image);
      to.centre.insert(to.centre.end(), from.centre.begin(), from.centre.end());
      to.zeta_mm.insert(to.zeta_mm.end(), from.zeta_mm.begin(), from.zeta_mm.end());
      to.theta.insert(to.theta.end(), from.theta.begin(), from.theta.end());
      to.first_sample.push_back(static_cast<std::uint32_t>(to.image_of.size()));
    }
    set.images.push_back(std::move(f.image));
  }
  return set;
}

}  // namespace hf::hso
