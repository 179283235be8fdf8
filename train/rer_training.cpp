#include "train/rer_training.hpp"

#include "datasets/core/error.hpp"
#include "datasets/benchmark_layouts.hpp"
#include "datasets/pack_list.hpp"
#include "models/cdo/cdo_tracker_file.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/model_file.hpp"
#include "models/rer/cascade.hpp"
#include "models/rer/depth_features.hpp"
#include "models/hand/hand_rig.hpp"
#include "models/rer/file_fingerprint.hpp"
#include "models/rer/frame_feature_reader.hpp"
#include "models/rer/perturbed_samples.hpp"
#include "models/rer/rer_model_file.hpp"

#include <chrono>
#include <fmt/format.h>

namespace hf::train {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

RerTrainingSummary run_rer_training(const RerTrainingJob& job) {
  job.settings.check(job.config_file.empty() ? "rer settings" : job.config_file);
  // 1. The tracker and the frames.
  if (models::read_model_kind(job.tracker_model) != cdo::kCdoTrackerKind)
    throw core::Error(fmt::format("{}: not a CDO tracker file (kind {})", job.tracker_model.string(), cdo::kCdoTrackerKind));
  const cdo::CdoTrackerModel tracker = cdo::load_cdo_tracker(job.tracker_model);
  rer::TrackerParts parts;
  parts.forest = std::make_shared<const forest::HandPartForest>(forest::load_hand_part_forest(tracker.forest_model));
  parts.kinematics = std::make_shared<const hand::HandKinematics>(std::make_shared<const hand::HandRig>(hand::load_default_hand_rig()));
  parts.settings = tracker.settings;
  const datasets::PackList data(job.data);

  // 2. Samples by perturbing the tracker.
  auto t0 = std::chrono::steady_clock::now();
  const rer::PerturbedSamples samples = rer::make_perturbed_samples(data, parts, job.settings.perturbation);
  const double sample_seconds = seconds_since(t0);

  // 3. Offsets; 4. the cascade.
  rer::RerModel m;
  m.settings = job.settings;
  m.depth_range_mm = tracker.hand_depth_extent_mm;
  m.offsets_mm = rer::draw_offsets(job.settings.features, datasets::canonical::kCount);
  rer::FrameFeatureReader reader(data, samples.frame, m.offsets_mm, m.depth_range_mm);
  t0 = std::chrono::steady_clock::now();
  std::vector<rer::TierReport> tiers;
  m.tiers = rer::train_cascade(samples.start, samples.truth, reader, job.settings.cascade, &tiers);
  const double cascade_seconds = seconds_since(t0);

  // 5. The model file.
  m.tracker = {job.tracker_model, rer::file_fingerprint_fnv1a(job.tracker_model), rer::file_fingerprint_fnv1a(tracker.forest_model)};
  m.training_camera = data.camera();
  m.training_data = data.identity();
  nlohmann::json& r = m.training_report;
  r["frames"] = samples.frames;
  r["frames_without_hand"] = samples.frames_without_hand;
  r["frames_without_truth"] = samples.frames_without_truth;
  r["samples"] = samples.frame.size();
  r["tracked_samples"] = samples.tracked;
  r["cdo_frames_simulated"] = samples.simulated_frames;
  r["cdo_reinitialisations"] = samples.reinitialisations;
  r["feature_dimension"] = m.offsets_mm.cols();
  const auto joint_error = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).reshaped(3, a.size() / 3).colwise().norm().mean();
  };
  r["mean_joint_error_start_mm"] = joint_error(samples.start, samples.truth);
  for (const rer::TierReport& t : tiers)
    r["tiers"].push_back({{"components", t.components},
                          {"kept_variance", t.kept_variance},
                          {"mean_abs_residual_before_mm", t.mean_residual_before},
                          {"mean_abs_residual_after_mm", t.mean_residual_after}});
  nlohmann::json config = m.settings.to_json();
  config["data"] = nlohmann::json::array();
  for (const auto& d : job.data) config["data"].push_back(d.string());
  config["tracker_model"] = job.tracker_model.string();
  config["config_file"] = job.config_file;
  m.provenance = core::Provenance{"hf-train rer", core::tool_version(), core::git_revision(), m.settings.perturbation.seed, config};
  rer::save_rer_model(job.out, m, job.keep_pca_basis ? rer::RerStorage::kPcaAndRidge : rer::RerStorage::kFolded);
  // Timings go to the summary only: the model's bytes depend on the seed and the data alone.
  RerTrainingSummary summary{r};
  summary.report["sample_seconds"] = sample_seconds;
  summary.report["cascade_seconds"] = cascade_seconds;
  return summary;
}

std::string RerTrainingSummary::table() const {
  std::string s = fmt::format("frames                 {} ({} without a hand, {} without all 21 joints)\n", report["frames"].get<std::size_t>(),
                              report["frames_without_hand"].get<std::size_t>(), report["frames_without_truth"].get<std::size_t>());
  s += fmt::format("samples                {} ({} of them tracked; {} CDO frames simulated, {} re-initialisations)\n",
                   report["samples"].get<std::size_t>(), report["tracked_samples"].get<std::size_t>(),
                   report["cdo_frames_simulated"].get<std::size_t>(), report["cdo_reinitialisations"].get<std::size_t>());
  s += fmt::format("features               {} per sample\n", report["feature_dimension"].get<long>());
  s += fmt::format("CDO mean joint error   {:.2f} mm on the training samples\n", report["mean_joint_error_start_mm"].get<double>());
  int k = 0;
  for (const auto& t : report["tiers"])
    s += fmt::format("tier {}                 {} components ({:.1f} % of the variance), mean |residual| {:.2f} -> {:.2f} mm\n", k++,
                     t["components"].get<long>(), 100 * t["kept_variance"].get<double>(), t["mean_abs_residual_before_mm"].get<double>(),
                     t["mean_abs_residual_after_mm"].get<double>());
  s += fmt::format("seconds                {:.1f} samples, {:.1f} cascade\n", report["sample_seconds"].get<double>(),
                   report["cascade_seconds"].get<double>());
  return s;
}

}  // namespace hf::train
