// The AR-glasses hand model estimator (models/fingertip/) as a Predictor: with a blob classifier
// (model kind "fingertip-blob-svr", from hf-train svm) or untrained (`--method fingertips`, every
// blob in the area window is a hand candidate). Its fingertips carry no finger identity, so they
// fill the layout's five tip slots in detection order and the predictions are marked
// fingertips_unordered (hf-eval then matches them one-to-one, Hungarian). The wrist joint, where the
// layout has one, is the midpoint of the two wrist points. Tracking holds occluded tips at their
// last position, so it runs frames in order and starts afresh at each sequence.
#include "eval/predict/predictor_registry.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/atomic_write.hpp"
#include "models/fingertip/hand_model_estimator.hpp"

#include <CLI/CLI.hpp>
#include <optional>

namespace hf::predict {

namespace {

class FingertipPredictor final : public Predictor {
 public:
  FingertipPredictor(fingertip::EstimatorSettings settings, std::optional<fingertip::BlobClassifier> classifier,
                     std::filesystem::path classifier_model, bool tracked, std::filesystem::path keypoints_out)
      : estimator_(settings, std::move(classifier)),
        tracker_(settings.tracker),
        classifier_model_(std::move(classifier_model)),
        tracked_(tracked),
        keypoints_out_(std::move(keypoints_out)) {}

  std::string method() const override { return "ar-glasses-fingertips"; }
  nlohmann::json config() const override {
    return {{"estimator", estimator_.settings().to_json()}, {"classifier_model", classifier_model_.string()}, {"tracked", tracked_}};
  }
  std::uint64_t seed() const override { return 0; }
  const datasets::JointLayout& joint_layout(const datasets::JointLayout& data_layout) const override { return data_layout; }
  bool fingertips_unordered() const override { return true; }
  int part_class_count() const override { return 0; }
  bool stateful() const override { return tracked_; }

  void begin_sequence(const std::string&) override { tracker_.reset(); }

  FramePrediction predict(const datasets::Frame& frame, std::size_t) override {
    const fingertip::HandModel m =
        tracked_ ? estimator_.estimate_tracked(frame.depth, frame.camera, tracker_) : estimator_.estimate(frame.depth, frame.camera);
    const datasets::BenchmarkJoints& joints = datasets::benchmark_joints(frame.layout->name());
    const int wrist = joints.layout.find("wrist");
    const std::vector<Eigen::Vector3d> tips = m.detected_fingertips_mm();
    FramePrediction p;
    p.joints = datasets::JointPositions(joints.layout.size());
    for (std::size_t k = 0; k < tips.size() && k < joints.fingertips.size(); ++k) p.joints.set(joints.fingertips[k], tips[k]);
    if (m.found && wrist >= 0 && m.wrist[0].valid && m.wrist[1].valid)
      p.joints.set(wrist, 0.5 * (m.wrist[0].xyz_mm + m.wrist[1].xyz_mm));
    p.figures = {{"frames_with_hand_found", static_cast<std::uint64_t>(m.found)}, {"fingertips_detected", tips.size()}};
    if (!keypoints_out_.empty()) {
      p.record = m.to_json();
      p.record["frame_id"] = frame.id;
    }
    return p;
  }

  void finish(const std::vector<nlohmann::json>& records, const core::Provenance& provenance) override {
    if (keypoints_out_.empty()) return;
    const nlohmann::json j{{"provenance", provenance.to_json()},
                           {"keypoint_names", fingertip::HandModel::keypoint_names()},
                           {"frames", records}};
    core::write_file_atomically(keypoints_out_, j.dump(1) + "\n");
  }

 private:
  fingertip::HandModelEstimator estimator_;
  fingertip::FingertipTracker tracker_;
  std::filesystem::path classifier_model_;
  bool tracked_;
  std::filesystem::path keypoints_out_;
};

class FingertipFactory final : public PredictorFactory {
 public:
  void add_flags(CLI::App& flags) override {
    flags.add_option("--settings", settings_toml_, "estimator settings TOML ([planes], [blobs], ...; default: the built-in defaults)")
        ->check(CLI::ExistingFile);
    flags.add_option("--keypoints", keypoints_out_, "also write every frame's 8-keypoint hand model as JSON");
    flags.add_flag("!--no-tracking", tracked_, "do not hold occluded tips at their last position (frames then run in parallel)");
  }

  std::unique_ptr<Predictor> create(const std::filesystem::path& model) const override {
    const fingertip::EstimatorSettings settings =
        settings_toml_.empty() ? fingertip::EstimatorSettings{} : fingertip::EstimatorSettings::from_toml_file(settings_toml_);
    std::optional<fingertip::BlobClassifier> classifier;
    if (!model.empty()) classifier = fingertip::BlobClassifier::load(model);
    return std::make_unique<FingertipPredictor>(settings, std::move(classifier), model, tracked_, keypoints_out_);
  }

 private:
  std::filesystem::path settings_toml_, keypoints_out_;
  bool tracked_ = true;
};

[[maybe_unused]] const bool kRegistered = register_predictor_family(
    {fingertip::kBlobClassifierKind, "fingertips", "AR-glasses fingertip estimator (model kind fingertip-blob-svr, or --method fingertips)",
     [] { return std::make_unique<FingertipFactory>(); }});

}  // namespace

}  // namespace hf::predict
