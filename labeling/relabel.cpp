#include "labeling/relabel.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "datasets/dataset_registry.hpp"
#include "labeling/bone_segments.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>

namespace hf::labeling {

nlohmann::json RelabelSettings::to_json() const {
  return {{"ik",
           {{"max_iterations", ik.max_iterations},
            {"fit_global_scale", ik.fit_global_scale},
            {"fit_bone_scales", ik.fit_bone_scales},
            {"scale_min", ik.scale_min},
            {"scale_max", ik.scale_max},
            {"joint_weight", ik.joint_weight}}},
          {"label", label.to_json()},
          {"max_frames", max_frames},
          {"surface_to_joint_depth_mm", surface_to_joint_depth_mm},
          {"depth_alignment_iterations", depth_alignment_iterations},
          {"depth_alignment_window_mm", depth_alignment_window_mm}};
}

namespace {
double mean_abs(const std::vector<double>& x) {
  double sum = 0;
  for (double v : x) sum += std::abs(v);
  return x.empty() ? 0.0 : sum / static_cast<double>(x.size());
}
}  // namespace

nlohmann::json RelabelSummary::to_json() const {
  nlohmann::json per_joint = nlohmann::json::object();
  for (int c = 0; c < datasets::canonical::kCount; ++c)
    per_joint[datasets::canonical_layout().joint_name(c)] = joint_residual_count[c] ? joint_residual_sum_mm[c] / joint_residual_count[c] : 0.0;
  double ik_mean = 0, unl = 0;
  for (double x : ik_mean_residual_mm) ik_mean += x;
  for (double x : unlabelled_fraction) unl += x;
  return {{"frames", frames},
          {"ik_mean_residual_mm", frames ? ik_mean / frames : 0.0},
          {"ik_mean_residual_per_joint_mm", per_joint},
          {"ik_mean_residual_per_frame_mm", ik_mean_residual_mm},
          {"unlabelled_fraction_of_hand_pixels", stats.unlabelled_fraction()},
          {"unlabelled_fraction_per_frame", unlabelled_fraction},
          {"depth_alignment_mean_abs_shift_mm", mean_abs(depth_shift_mm)},
          {"mean_unlabelled_fraction_per_frame", frames ? unl / frames : 0.0},
          {"disagreement_fraction_of_hand_pixels", stats.disagreement_fraction()},
          {"pixels",
           {{"valid", stats.valid},
            {"hand", stats.hand_pixels()},
            {"labelled", stats.agree},
            {"measured_behind_model", stats.measured_behind},
            {"measured_in_front_of_model", stats.measured_front},
            {"missed_by_model", stats.missed_hand},
            {"background", stats.background}}},
          {"ray_vs_nearest_bone_agreement", nearest_agreement.fraction()},
          {"ray_vs_nearest_bone_pixels_compared", nearest_agreement.compared},
          {"rays_cast", rays_cast}};
}

FrameRelabel relabel_frame(const datasets::Frame& frame, HandRenderer& renderer, const hand::HandIk& ik, const RelabelSettings& s) {
  FrameRelabel out;
  if (!frame.layout) throw core::Error(fmt::format("frame '{}': no joint layout", frame.id));
  datasets::JointPositions targets;
  try {
    targets = datasets::canonical_joints(frame);
    if (s.surface_to_joint_depth_mm != 0)
      for (int c = 0; c < targets.size(); ++c)
        if (targets.valid[c]) targets.xyz_mm.col(c) += s.surface_to_joint_depth_mm * targets.xyz_mm.col(c).normalized();
    out.ik = ik.fit(targets);
  } catch (const core::Error& e) {
    throw core::Error(fmt::format("frame '{}': {}", frame.id, e.what()));
  }
  renderer.set_pose(out.ik.pose);
  hand::HandPose aligned = out.ik.pose;
  for (int it = 0; it < s.depth_alignment_iterations; ++it) {
    const RenderedFrame r = renderer.render(frame.camera);
    std::vector<float> diffs;
    diffs.reserve(r.depth.valid_count());
    for (int v = r.region.v0; v < r.region.v1; ++v)
      for (int u = r.region.u0; u < r.region.u1; ++u) {
        if (!r.depth.valid(u, v) || !frame.depth.valid(u, v)) continue;
        const float d = frame.depth.depth_mm(u, v) - r.depth.depth_mm(u, v);
        if (std::abs(d) < s.depth_alignment_window_mm) diffs.push_back(d);
      }
    if (diffs.size() < 50) break;  // too little overlap to trust a median
    std::nth_element(diffs.begin(), diffs.begin() + diffs.size() / 2, diffs.end());
    const double shift_mm = diffs[diffs.size() / 2];
    // Scaling the whole hand about the camera centre by (z + shift) / z moves every point along its
    // own viewing ray and keeps the projection (the silhouette the joints were fitted to) in place:
    // the wrist slides along its ray and the hand grows with it.
    const double z = aligned.wrist_position_mm.z();
    if (!(z > 1.0) || !(z + shift_mm > 1.0)) break;
    const double factor = (z + shift_mm) / z;
    aligned.wrist_position_mm *= factor;
    aligned.global_scale *= factor;
    out.depth_shift_mm += shift_mm;
    renderer.set_pose(aligned);
    if (std::abs(shift_mm) < 0.5) break;
  }
  if (out.depth_shift_mm != 0) {
    // The residuals of the pose that labels the frame, against the same targets as the fit.
    const int iterations = out.ik.iterations;
    out.ik = ik.evaluate(aligned, targets);
    out.ik.iterations = iterations;
  }
  LabelResult l = label_by_ray_casting(renderer, frame.depth, frame.camera, s.label);
  std::vector<std::uint8_t> mask(l.outcome.size());
  for (std::size_t k = 0; k < mask.size(); ++k)
    mask[k] = l.outcome[k] != PixelOutcome::kInvalid && l.outcome[k] != PixelOutcome::kBackground;
  const datasets::PartLabelImage nearest =
      label_by_nearest_bone(bone_segments(renderer.rig(), renderer.joint_transforms()), frame.depth, frame.camera, mask);
  out.nearest_agreement = compare_labels(l.parts, nearest);
  out.stats = l.stats;
  out.rays_cast = l.rays_cast;
  out.frame = frame;
  out.frame.parts = std::move(l.parts);
  return out;
}

RelabelSummary relabel_source(const datasets::FrameSource& source, std::shared_ptr<const hand::HandKinematics> kinematics,
                              const RelabelSettings& s, const std::function<void(FrameRelabel&&)>& sink, core::Progress* progress) {
  const hand::HandIk ik(kinematics, hand::JointLimits::anatomical(), s.ik);
  const std::size_t n = s.max_frames ? std::min(s.max_frames, source.size()) : source.size();
  std::vector<std::unique_ptr<HandRenderer>> renderers(static_cast<std::size_t>(omp_get_max_threads()));
  for (auto& r : renderers) r = std::make_unique<HandRenderer>(kinematics);
  RelabelSummary sum;
  sum.joint_residual_sum_mm.assign(datasets::canonical::kCount, 0.0);
  sum.joint_residual_count.assign(datasets::canonical::kCount, 0);
  constexpr std::size_t kBatch = 32;
  std::vector<FrameRelabel> batch(kBatch);
  for (std::size_t first = 0; first < n; first += kBatch) {
    const std::size_t count = std::min(kBatch, n - first);
    core::ParallelFailures failures;
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t i = 0; i < count; ++i) {
      failures.run(i, [&] {
        batch[i] = relabel_frame(source.load(first + i), *renderers[static_cast<std::size_t>(omp_get_thread_num())], ik, s);
      });
      if (progress) progress->tick();
    }
    failures.rethrow();
    for (std::size_t i = 0; i < count; ++i) {
      FrameRelabel& f = batch[i];
      ++sum.frames;
      sum.ik_mean_residual_mm.push_back(f.ik.mean_residual_mm);
      sum.depth_shift_mm.push_back(f.depth_shift_mm);
      sum.unlabelled_fraction.push_back(f.stats.unlabelled_fraction());
      for (int c = 0; c < datasets::canonical::kCount; ++c)
        if (f.ik.residual_mm[c] >= 0) {
          sum.joint_residual_sum_mm[c] += f.ik.residual_mm[c];
          ++sum.joint_residual_count[c];
        }
      sum.stats += f.stats;
      sum.rays_cast += f.rays_cast;
      sum.nearest_agreement += f.nearest_agreement;
      if (sink) sink(std::move(f));
    }
  }
  return sum;
}

}  // namespace hf::labeling
