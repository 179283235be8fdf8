#include "eval/predict/bench/rer_bench.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/bench_clock.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/provenance.hpp"
#include "datasets/pack_list.hpp"
#include "models/cdo/cdo_tracker.hpp"
#include "models/rer/depth_features.hpp"
#include "models/rer/rer_with_tracker.hpp"

#include <cstdlib>
#include <ctime>
#include <fmt/format.h>

namespace hf::predict {

namespace {
using core::bench::thread_cpu_seconds;
using core::bench::load_average_1min;


// Mean joint error of one frame over the joints valid in both; -1 when none is.
double frame_error_mm(const datasets::JointPositions& predicted, const datasets::JointPositions& truth, std::vector<double>* joint_sum,
                      std::vector<std::size_t>* joint_count) {
  double sum = 0;
  int n = 0;
  for (int j = 0; j < truth.size(); ++j)
    if (truth.valid[j] && predicted.valid[j]) {
      const double e = (predicted.xyz_mm.col(j) - truth.xyz_mm.col(j)).norm();
      sum += e, ++n, (*joint_sum)[j] += e, ++(*joint_count)[j];
    }
  return n ? sum / n : -1.0;
}

}  // namespace

nlohmann::json run_rer_bench_report(const std::filesystem::path& rer_model, const std::vector<std::filesystem::path>& packs,
                                    std::size_t max_frames, bool independent_frames) {
  const rer::RerWithTracker loaded = rer::load_rer_with_tracker(rer_model);
  const rer::RerModel& model = loaded.rer;
  cdo::CdoTracker tracker(loaded.parts.kinematics, loaded.parts.forest, loaded.parts.settings);
  const datasets::PackList data(packs);
  const std::size_t frames = std::min(max_frames, data.size());
  if (frames == 0) throw core::Error("bench-rer: no frames");
  const std::size_t tiers = model.tiers.size();
  const double load_start = load_average_1min();

  double cdo_seconds = 0;
  std::vector<double> tier_seconds(tiers, 0.0);
  // Stage 0: CDO alone; stage k: after tier k.
  std::vector<std::vector<double>> frame_error(tiers + 1);
  std::vector<std::vector<double>> joint_sum(tiers + 1, std::vector<double>(datasets::canonical::kCount, 0.0));
  std::vector<std::vector<std::size_t>> joint_count(tiers + 1, std::vector<std::size_t>(datasets::canonical::kCount, 0));
  std::size_t no_hand = 0, worse = 0, scored = 0;
  std::string sequence;
  std::vector<std::size_t> scored_index;  // the pack index of each scored frame
  nlohmann::json sequence_starts = nlohmann::json::array();
  Eigen::VectorXf x(model.offsets_mm.cols());
  for (std::size_t i = 0; i < frames; ++i) {
    const datasets::Frame f = data.load(i);
    const datasets::JointPositions truth = datasets::canonical_joints(f);
    if (i == 0 || f.sequence != sequence) sequence_starts.push_back({{"sequence", f.sequence}, {"frame", i}});
    if (independent_frames || i == 0 || f.sequence != sequence) tracker.reset(), sequence = f.sequence;
    double t = thread_cpu_seconds();
    const cdo::TrackedFrame tracked = tracker.track(f, i);
    double now = thread_cpu_seconds();
    cdo_seconds += now - t;
    if (!tracked.hand) {
      ++no_hand;
      continue;
    }
    datasets::JointPositions joints = tracked.joints;
    std::vector<double> e(tiers + 1);
    e[0] = frame_error_mm(joints, truth, &joint_sum[0], &joint_count[0]);
    for (std::size_t k = 0; k < tiers; ++k) {
      t = thread_cpu_seconds();
      // One tier of rer::refine_joints, timed apart.
      rer::read_features(f, joints.xyz_mm, model.offsets_mm, model.depth_range_mm, x.data());
      const Eigen::VectorXf update = model.tiers[k].w * x + model.tiers[k].c;
      joints.xyz_mm += model.settings.cascade.step_fraction * Eigen::Map<const Eigen::Matrix3Xf>(update.data(), 3, joints.size()).cast<double>();
      tier_seconds[k] += thread_cpu_seconds() - t;
      e[k + 1] = frame_error_mm(joints, truth, &joint_sum[k + 1], &joint_count[k + 1]);
    }
    if (e[0] < 0) continue;
    ++scored;
    scored_index.push_back(i);
    worse += e[tiers] > e[0];
    for (std::size_t k = 0; k <= tiers; ++k) frame_error[k].push_back(e[k]);
  }
  if (scored == 0) throw core::Error("bench-rer: no frame with a hand and ground truth");
  double rer_seconds = 0;
  for (double s : tier_seconds) rer_seconds += s;
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  };
  auto per_joint = [&](std::size_t k) {
    nlohmann::json j;
    for (int c = 0; c < datasets::canonical::kCount; ++c)
      j[datasets::canonical_layout().joint_name(c)] = joint_count[k][c] ? joint_sum[k][c] / static_cast<double>(joint_count[k][c]) : 0.0;
    return j;
  };
  nlohmann::json r;
  r["rer_model"] = rer_model.string();
  r["tracker_model"] = loaded.tracker_path.string();
  r["data"] = data.identity();
  r["frames"] = frames;
  r["scored_frames"] = scored;
  r["cdo_no_hand_frames"] = no_hand;
  r["independent_frames"] = independent_frames;
  r["rer_settings"] = model.settings.to_json();
  r["cdo_mean_error_mm"] = mean(frame_error[0]);
  for (std::size_t k = 0; k < tiers; ++k) r["mean_error_after_tier_mm"].push_back(mean(frame_error[k + 1]));
  r["rer_mean_error_mm"] = mean(frame_error[tiers]);
  r["rer_change_percent"] = 100 * (mean(frame_error[tiers]) / mean(frame_error[0]) - 1);
  r["rer_worse_frames"] = worse;
  r["cdo_mean_error_per_joint_mm"] = per_joint(0);
  r["rer_mean_error_per_joint_mm"] = per_joint(tiers);
  r["per_frame_cdo_error_mm"] = frame_error[0];
  r["per_frame_rer_error_mm"] = frame_error[tiers];
  r["per_frame_index"] = scored_index;
  r["sequence_starts"] = sequence_starts;
  r["cdo_ms_per_frame"] = 1000 * cdo_seconds / static_cast<double>(frames);
  for (std::size_t k = 0; k < tiers; ++k) r["rer_tier_ms_per_frame"].push_back(1000 * tier_seconds[k] / static_cast<double>(scored + 0.0));
  r["rer_ms_per_frame"] = 1000 * rer_seconds / static_cast<double>(scored);
  const double both = cdo_seconds + rer_seconds;
  r["cdo_frames_per_cpu_second"] = cdo_seconds > 0 ? static_cast<double>(frames) / cdo_seconds : 0;
  r["cdo_rer_frames_per_cpu_second"] = both > 0 ? static_cast<double>(frames) / both : 0;
  r["cdo_rer_speed_over_cdo"] = both > 0 ? cdo_seconds / both : 0;
  r["load_average_1min_at_start"] = load_start;
  r["load_average_1min_at_end"] = load_average_1min();
  r["paper"] = {{"frames_per_second", 40}, {"rer_change_percent", -32}};
  r["provenance"] = core::Provenance{"hf-predict bench-rer", core::tool_version(), core::git_revision(), model.settings.perturbation.seed,
                                     r["rer_settings"]}.to_json();

  fmt::print("CDO + RER vs CDO alone, {} frames ({} scored), single thread (CPU time)\n", frames, scored);
  fmt::print("  {:<18} {:8.3f} ms/frame  {:8.1f} fps\n", "CDO", r["cdo_ms_per_frame"].get<double>(), r["cdo_frames_per_cpu_second"].get<double>());
  for (std::size_t k = 0; k < tiers; ++k) fmt::print("  RER tier {:<9} {:8.3f} ms/frame\n", k, r["rer_tier_ms_per_frame"][k].get<double>());
  fmt::print("  {:<18} {:8.3f} ms/frame  {:8.1f} fps (paper: 40 fps; goal 200)\n", "CDO + RER", 1000 * both / static_cast<double>(frames),
             r["cdo_rer_frames_per_cpu_second"].get<double>());
  fmt::print("  CDO + RER speed / CDO speed: {:.3f}\n", r["cdo_rer_speed_over_cdo"].get<double>());
  fmt::print("  mean joint error: CDO {:.2f} mm", mean(frame_error[0]));
  for (std::size_t k = 0; k < tiers; ++k) fmt::print(", after tier {} {:.2f} mm", k, mean(frame_error[k + 1]));
  fmt::print("\n  RER: {:+.1f} % (paper: -32 %), worse on {} of {} frames; {} frame(s) without a hand\n", r["rer_change_percent"].get<double>(),
             worse, scored, no_hand);
  fmt::print("  load average (1 min): {:.2f} at the start, {:.2f} at the end\n", load_start, r["load_average_1min_at_end"].get<double>());
  return r;
}

}  // namespace hf::predict
