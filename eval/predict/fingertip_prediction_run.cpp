#include "eval/predict/fingertip_prediction_run.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/community_format.hpp"
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/progress.hpp"
#include "eval/prediction_file.hpp"
#include "models/fingertip/hand_model_estimator.hpp"

#include <chrono>
#include <fmt/format.h>
#include <limits>

namespace hf::eval {

std::string FingertipPredictionSummary::table() const {
  return fmt::format(
      "fingertip estimator predictions\n"
      "  frames                       {}\n"
      "  frames with a hand found     {} ({:.1f} %)\n"
      "  fingertips detected          {} ({:.2f} per frame)\n"
      "  frames per second            {:.1f}\n",
      frames, hands_found, frames ? 100.0 * hands_found / frames : 0.0, fingertips_detected,
      frames ? double(fingertips_detected) / frames : 0.0, seconds > 0 ? frames / seconds : 0.0);
}

nlohmann::json FingertipPredictionSummary::to_json() const {
  return {{"frames", frames},
          {"frames_with_hand_found", hands_found},
          {"fingertips_detected", fingertips_detected},
          {"seconds", seconds},
          {"frames_per_second", seconds > 0 ? frames / seconds : 0.0},
          {"config", config}};
}

FingertipPredictionSummary run_fingertip_prediction(const FingertipPredictionJob& job) {
  if (job.out.empty()) throw Error("hf-predict --method fingertips needs --out");
  const auto t0 = std::chrono::steady_clock::now();
  OpenedDataset data = open_dataset(job.dataset, job.root, job.options);
  const FrameSource& source = *data.source;
  fingertip::EstimatorSettings settings =
      job.settings_toml.empty() ? fingertip::EstimatorSettings{} : fingertip::EstimatorSettings::from_toml_file(job.settings_toml);
  std::optional<fingertip::BlobClassifier> classifier;
  if (!job.classifier_model.empty()) classifier = fingertip::BlobClassifier::load(job.classifier_model);
  const fingertip::HandModelEstimator estimator(settings, classifier);
  fingertip::FingertipTracker tracker(settings.tracker);

  const std::string layout = source.layout().name();
  const BenchmarkJoints& joints = benchmark_joints(layout);
  const int J = joints.layout.size();
  const int wrist = joints.layout.find("wrist");
  const std::size_t n = source.size();

  FingertipPredictionSummary s;
  s.frames = n;
  s.config = {{"method", "fingertips"},
              {"dataset", data.config},
              {"estimator", settings.to_json()},
              {"classifier_model", job.classifier_model.string()},
              {"tracked", job.tracked}};
  PredictionFile pred;
  pred.method = "ar-glasses-fingertips";
  pred.camera = source.camera();
  pred.provenance.tool = "hf-predict --method fingertips";
  pred.provenance.config = s.config;
  pred.poses.joint_set = layout;
  pred.poses.fingertips_unordered = true;
  pred.poses.resize(n, J);

  nlohmann::json keypoints = nlohmann::json::array();
  Progress progress("fingertips", n);
  std::string last_sequence;
  // Frame order matters for the tracker: one pass, in order.
  for (std::size_t i = 0; i < n; ++i) {
    const Frame f = source.load(i);
    if (i == 0 || f.sequence != last_sequence) tracker.reset();
    last_sequence = f.sequence;
    pred.poses.frame_ids[i] = f.id;
    pred.poses.sequences[i] = f.sequence;
    const fingertip::HandModel m = job.tracked ? estimator.estimate_tracked(f.depth, f.camera, tracker)
                                               : estimator.estimate(f.depth, f.camera);
    s.hands_found += m.found;
    const std::vector<Eigen::Vector3d> tips = m.detected_fingertips_mm();
    s.fingertips_detected += tips.size();
    const auto put = [&](int j, const Eigen::Vector3d& p) {
      pred.poses.valid[i * J + j] = 1;
      for (int a = 0; a < 3; ++a) pred.poses.xyz_mm[(i * J + j) * 3 + a] = p[a];
    };
    for (std::size_t k = 0; k < tips.size() && k < joints.fingertips.size(); ++k) put(joints.fingertips[k], tips[k]);
    if (m.found && wrist >= 0 && m.wrist[0].valid && m.wrist[1].valid)
      put(wrist, 0.5 * (m.wrist[0].xyz_mm + m.wrist[1].xyz_mm));
    if (!job.keypoints_out.empty()) {
      nlohmann::json fj = m.to_json();
      fj["frame_id"] = f.id;
      keypoints.push_back(std::move(fj));
    }
    progress.tick();
  }
  progress.finish();
  write_predictions(job.out, pred);
  if (!job.text_out.empty()) {
    UvdTable t;
    t.joint_count = J;
    t.frame_names = pred.poses.frame_ids;
    t.uvd.assign(n * 3 * J, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < J; ++j)
        if (pred.poses.is_valid(i, j)) {
          const Eigen::Vector3d uvd = pred.camera.xyz_to_uvd(Eigen::Vector3d(pred.poses.joint(i, j)));
          for (int a = 0; a < 3; ++a) t.uvd[(i * J + j) * 3 + a] = uvd(a);
        }
    write_uvd_file(job.text_out, t);
  }
  if (!job.keypoints_out.empty()) {
    const nlohmann::json j{{"provenance", pred.provenance.to_json()},
                           {"keypoint_names", fingertip::HandModel::keypoint_names()},
                           {"frames", std::move(keypoints)}};
    write_file_atomically(job.keypoints_out, j.dump(1) + "\n");
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace hf::eval
