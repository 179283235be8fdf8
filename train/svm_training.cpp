#include "train/svm_training.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/progress.hpp"
#include "datasets/cvar_loader.hpp"
#include "models/fingertip/hand_model_estimator.hpp"
#include "train/blob_training_set.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace hf::train {

std::string SvmTrainingSummary::table() const {
  std::string t = fmt::format("{:<22} {:>7} {:>10} {:>14} {:>14}\n", "source", "frames", "hand", "non-hand", "no blob");
  for (const Source& s : sources)
    t += fmt::format("{:<22} {:>7} {:>10} {:>14} {:>14}\n", s.name, s.frames, s.hand_blobs, s.non_hand_blobs,
                     s.frames_without_blob);
  if (!folds.empty()) {
    t += fmt::format("leave-one-folder-out (training folders only):\n{:<10} {:>6} {:>9} {:>10} {:>8}\n", "held out", "hand",
                     "non-hand", "precision", "recall");
    for (const Fold& f : folds) {
      t += fmt::format("{:<10} {:>6} {:>9} {:>9.1f}% {:>7.1f}%   recall / non-hand passed at", f.held_out, f.hand, f.non_hand,
                       100 * f.precision(), 100 * f.recall());
      for (std::size_t k = 0; k < kFoldThresholds.size(); ++k)
        t += fmt::format(" {}: {:.1f}% / {}", kFoldThresholds[k], f.hand ? 100.0 * f.hand_passed_at[k] / f.hand : 100.0,
                         f.non_hand_passed_at[k]);
      t += "\n";
    }
  }
  t += fmt::format("trained on {} hand and {} non-hand samples ({} repeated to balance); training-set agreement {:.1f}%\n",
                   hand_samples, non_hand_samples, balancing_repeats, 100.0 * training_set_agreement);
  return t;
}

nlohmann::json SvmTrainingSummary::to_json() const {
  nlohmann::json src = nlohmann::json::array();
  for (const Source& s : sources)
    src.push_back({{"source", s.name},
                   {"frames", s.frames},
                   {"hand_blobs", s.hand_blobs},
                   {"non_hand_blobs", s.non_hand_blobs},
                   {"frames_without_blob", s.frames_without_blob}});
  nlohmann::json fold_list = nlohmann::json::array();
  for (const Fold& f : folds)
    fold_list.push_back({{"held_out", f.held_out}, {"hand_blobs", f.hand}, {"hand_blobs_passed", f.hand_passed},
                         {"non_hand_blobs", f.non_hand}, {"non_hand_blobs_passed", f.non_hand_passed},
                         {"precision", f.precision()}, {"recall", f.recall()},
                         {"thresholds", kFoldThresholds}, {"hand_passed_at", f.hand_passed_at},
                         {"non_hand_passed_at", f.non_hand_passed_at}});
  return {{"provenance", provenance},
          {"sources", src},
          {"leave_one_folder_out", fold_list},
          {"balancing_repeats", balancing_repeats},
          {"hand_samples", hand_samples},
          {"non_hand_samples", non_hand_samples},
          {"training_set_agreement", training_set_agreement}};
}

SvmTrainingSummary run_svm_training(const SvmTrainingJob& job) {
  if (job.out.empty()) throw core::Error("svm training needs an output model file");
  const fingertip::HandModelEstimator estimator(job.settings);  // no classifier: every blob in the area window
  const fingertip::HandModelEstimator miner(job.mine_all_blobs ? mining_settings(job.settings) : job.settings);
  const std::pair<double, double> window{job.settings.blobs.min_area_m2, job.settings.blobs.max_area_m2};
  SvmTrainingSummary summary;
  // Real blobs per training folder (kept apart for the cross-validation), then the synthetic ones.
  std::vector<std::vector<fingertip::LabelledFeature>> per_folder;
  if (!job.folders.empty()) {
    if (job.cvar_root.empty()) throw core::Error("svm training: CVAR folders given without a CVAR root");
    for (const std::string& folder : job.folders) {
      datasets::CvarOptions o;
      o.folders = {folder};
      const datasets::CvarDataset data(job.cvar_root, o);
      core::Progress progress(fmt::format("svm samples {}", folder), data.size());
      per_folder.emplace_back();
      const TrainingSetCounts n = add_annotated_blobs(data, miner, window, per_folder.back(), [&] { progress.tick(); });
      progress.finish();
      summary.sources.push_back({fmt::format("cvar {}", folder), n.frames, n.hand_blobs, n.non_hand_blobs, n.frames_without_blob});
    }
  }
  std::vector<fingertip::LabelledFeature> synthetic;
  const TrainingSetCounts s = add_synthetic_blobs(datasets::cvar_camera(), job.synthetic_hands, job.synthetic_distractors, job.seed,
                                                  estimator, synthetic);
  summary.sources.push_back({"synthetic", s.frames, s.hand_blobs, s.non_hand_blobs, s.frames_without_blob});
  const TrainingSetCounts h = add_held_object_blobs(datasets::cvar_camera(), job.held_object_scenes, job.seed, estimator, synthetic);
  summary.sources.push_back({"synthetic held objects", h.frames, h.hand_blobs, h.non_hand_blobs, h.frames_without_blob});
  // The training set without the folder `skip` (-1: all folders), balanced when asked.
  auto assemble = [&](int skip) {
    std::vector<fingertip::LabelledFeature> set = synthetic;
    for (std::size_t f = 0; f < per_folder.size(); ++f)
      if (static_cast<int>(f) != skip) set.insert(set.end(), per_folder[f].begin(), per_folder[f].end());
    std::size_t repeats = job.balance ? balance_classes(set) : 0;
    return std::make_pair(std::move(set), repeats);
  };
  const double threshold = job.settings.classifier.confidence_threshold;
  if (job.cross_validate && per_folder.size() >= 2)
    for (std::size_t f = 0; f < per_folder.size(); ++f) {
      const std::vector<fingertip::LabelledFeature> set = assemble(static_cast<int>(f)).first;
      const fingertip::BlobClassifier fold_clf =
          fingertip::BlobClassifier::train(set, job.svr, job.settings.classifier.ray_count, job.settings.classifier.ray_step_deg,
                                           core::Provenance{job.tool, core::tool_version(), core::git_revision(), job.seed, {}});
      SvmTrainingSummary::Fold fold;
      fold.held_out = job.folders[f];
      fold.hand_passed_at.assign(SvmTrainingSummary::kFoldThresholds.size(), 0);
      fold.non_hand_passed_at.assign(SvmTrainingSummary::kFoldThresholds.size(), 0);
      for (const auto& x : per_folder[f]) {
        const double confidence = fold_clf.confidence(x.feature);
        for (std::size_t k = 0; k < SvmTrainingSummary::kFoldThresholds.size(); ++k)
          if (confidence >= SvmTrainingSummary::kFoldThresholds[k]) ++(x.is_hand ? fold.hand_passed_at : fold.non_hand_passed_at)[k];
        const bool passed = confidence >= threshold;
        if (x.is_hand) {
          ++fold.hand;
          fold.hand_passed += passed;
        } else {
          ++fold.non_hand;
          fold.non_hand_passed += passed;
        }
      }
      summary.folds.push_back(fold);
    }
  auto [samples, repeats] = assemble(-1);
  summary.balancing_repeats = repeats;
  if (samples.empty()) throw core::Error("svm training: no blobs to train on");
  nlohmann::json config = {{"settings", job.settings.to_json()},
                           {"cvar_root", job.cvar_root.string()},
                           {"folders", job.folders},
                           {"synthetic_hands", job.synthetic_hands},
                           {"synthetic_distractors", job.synthetic_distractors},
                           {"held_object_scenes", job.held_object_scenes},
                           {"mine_all_blobs", job.mine_all_blobs},
                           {"balance", job.balance},
                           {"cross_validate", job.cross_validate},
                           {"svr", job.svr.to_json()}};
  config.update(job.extra_config);
  const fingertip::BlobClassifier clf =
      fingertip::BlobClassifier::train(samples, job.svr, job.settings.classifier.ray_count, job.settings.classifier.ray_step_deg,
                            core::Provenance{job.tool, core::tool_version(), core::git_revision(), job.seed, config});
  std::size_t agree = 0;
  for (const fingertip::LabelledFeature& x : samples)
    agree += (clf.confidence(x.feature) >= threshold) == x.is_hand;
  clf.save(job.out);
  summary.hand_samples = clf.hand_samples();
  summary.non_hand_samples = clf.non_hand_samples();
  summary.training_set_agreement = static_cast<double>(agree) / static_cast<double>(samples.size());
  summary.provenance = clf.provenance().to_json();
  return summary;
}

}  // namespace hf::train
