// CDO + the Residual Error Regressor as a Predictor (model kind "rer", from hf-train rer;
// guided-optimisation paper §6): per frame the CDO tracker the RER model was trained with
// (models/rer/rer_with_tracker.hpp: checked by content fingerprint) tracks the hand, stateful over
// sequences as the CDO predictor; then the cascade refines its joints (models/rer/rer_model.hpp).
// The refined joints are the prediction; the tracker's own state carries on from its own estimate.
#include "eval/predict/predictor_registry.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "models/cdo/cdo_tracker.hpp"
#include "models/rer/rer_model_file.hpp"
#include "models/rer/rer_with_tracker.hpp"

#include <CLI/CLI.hpp>

namespace hf::predict {

namespace {

class RerPredictor final : public Predictor {
 public:
  RerPredictor(std::filesystem::path model_path, rer::RerWithTracker loaded, int tiers)
      : model_path_(std::move(model_path)), loaded_(std::move(loaded)), tiers_(tiers),
        tracker_(loaded_.parts.kinematics, loaded_.parts.forest, loaded_.parts.settings) {}

  std::string method() const override { return rer::kRerMethod; }
  nlohmann::json config() const override {
    return {{"model", model_path_.string()},
            {"tracker_model", loaded_.tracker_path.string()},
            {"forest_model", loaded_.tracker.forest_model.string()},
            {"rer_settings", loaded_.rer.settings.to_json()},
            {"tiers_applied", tiers_ < 0 ? static_cast<int>(loaded_.rer.tiers.size()) : tiers_},
            {"cdo_settings", tracker_.settings().to_json()},
            {"model_provenance", loaded_.rer.provenance.to_json()},
            {"tracker_provenance", loaded_.tracker.provenance.to_json()}};
  }
  std::uint64_t seed() const override { return tracker_.settings().cloud.seed; }
  const datasets::JointLayout& joint_layout(const datasets::JointLayout&) const override { return datasets::canonical_layout(); }
  bool fingertips_unordered() const override { return false; }
  int part_class_count() const override { return 0; }
  bool stateful() const override { return true; }

  void begin_sequence(const std::string&) override { tracker_.reset(); }
  FramePrediction predict(const datasets::Frame& frame, std::size_t frame_index) override {
    const cdo::TrackedFrame t = tracker_.track(frame, frame_index);
    FramePrediction p;
    p.joints = t.hand ? rer::refine_joints(loaded_.rer, frame, t.joints, tiers_) : t.joints;
    p.figures["cdo_no_hand_frames"] = t.hand ? 0 : 1;
    p.figures["cdo_reinitialised_frames"] = t.reinitialised ? 1 : 0;
    return p;
  }

 private:
  std::filesystem::path model_path_;
  rer::RerWithTracker loaded_;
  int tiers_;
  cdo::CdoTracker tracker_;
};

class RerFactory final : public PredictorFactory {
 public:
  void add_flags(CLI::App& flags) override {
    namespace cli = core::cli;
    flags.add_option("--rer-tracker", tracker_, "the CDO tracker file, when it has moved (its fingerprint must match the model's)");
    flags.add_option("--rer-tiers", tiers_, "apply only the first N tiers (default: all; 0 = CDO alone)")->check(cli::in_range(0, 10));
  }

  std::unique_ptr<Predictor> create(const std::filesystem::path& model) const override {
    if (model.empty()) throw core::Error("CDO + RER needs its model file (--model, from hf-train rer)");
    rer::RerWithTracker loaded = rer::load_rer_with_tracker(model, tracker_);
    if (tiers_ > static_cast<int>(loaded.rer.tiers.size()))
      throw core::Error(fmt::format("--rer-tiers {}: {} has {} tiers", tiers_, model.string(), loaded.rer.tiers.size()));
    return std::make_unique<RerPredictor>(model, std::move(loaded), tiers_);
  }

 private:
  std::string tracker_;
  int tiers_ = -1;
};

[[maybe_unused]] const bool kRegistered = register_predictor_family(
    {rer::kRerKind, "", "CDO tracker + residual error regressor (model kind rer)", [] { return std::make_unique<RerFactory>(); }});

}  // namespace

}  // namespace hf::predict
