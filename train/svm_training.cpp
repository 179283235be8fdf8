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
  t += fmt::format("trained on {} hand and {} non-hand blobs; training-set agreement {:.1f}%\n", hand_samples,
                   non_hand_samples, 100.0 * training_set_agreement);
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
  return {{"provenance", provenance},
          {"sources", src},
          {"hand_samples", hand_samples},
          {"non_hand_samples", non_hand_samples},
          {"training_set_agreement", training_set_agreement}};
}

SvmTrainingSummary run_svm_training(const SvmTrainingJob& job) {
  if (job.out.empty()) throw core::Error("svm training needs an output model file");
  const fingertip::HandModelEstimator estimator(job.settings);  // no classifier: every blob in the area window
  std::vector<fingertip::LabelledFeature> samples;
  SvmTrainingSummary summary;
  if (!job.folders.empty()) {
    if (job.cvar_root.empty()) throw core::Error("svm training: CVAR folders given without a CVAR root");
    datasets::CvarOptions o;
    o.folders = job.folders;
    const datasets::CvarDataset data(job.cvar_root, o);
    core::Progress progress("svm samples", data.size());
    const TrainingSetCounts n = add_annotated_blobs(data, estimator, samples, [&] { progress.tick(); });
    progress.finish();
    summary.sources.push_back({fmt::format("cvar {}", fmt::join(job.folders, ",")), n.frames, n.hand_blobs,
                               n.non_hand_blobs, n.frames_without_blob});
  }
  const TrainingSetCounts s = add_synthetic_blobs(datasets::cvar_camera(), job.synthetic_hands, job.synthetic_distractors, job.seed,
                                                  estimator, samples);
  summary.sources.push_back({"synthetic", s.frames, s.hand_blobs, s.non_hand_blobs, s.frames_without_blob});
  if (samples.empty()) throw core::Error("svm training: no blobs to train on");
  nlohmann::json config = {{"settings", job.settings.to_json()},
                           {"cvar_root", job.cvar_root.string()},
                           {"folders", job.folders},
                           {"synthetic_hands", job.synthetic_hands},
                           {"synthetic_distractors", job.synthetic_distractors},
                           {"svr", job.svr.to_json()}};
  config.update(job.extra_config);
  const fingertip::BlobClassifier clf =
      fingertip::BlobClassifier::train(samples, job.svr, job.settings.classifier.ray_count, job.settings.classifier.ray_step_deg,
                            core::Provenance{job.tool, core::tool_version(), core::git_revision(), job.seed, config});
  std::size_t agree = 0;
  for (const fingertip::LabelledFeature& x : samples)
    agree += (clf.confidence(x.feature) >= job.settings.classifier.confidence_threshold) == x.is_hand;
  clf.save(job.out);
  summary.hand_samples = clf.hand_samples();
  summary.non_hand_samples = clf.non_hand_samples();
  summary.training_set_agreement = static_cast<double>(agree) / static_cast<double>(samples.size());
  summary.provenance = clf.provenance().to_json();
  return summary;
}

}  // namespace hf::train
