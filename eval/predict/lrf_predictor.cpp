// The Latent Regression Forest as a Predictor (model kind "lrf", from hf-train lrf): segment the hand
// with the model's segmentation, take its centroid rho0, and search coarse to fine along the embedded
// latent tree model (models/lrf/lrf_prediction.hpp, Algorithm 2). Probes are rescaled from the model's
// training camera to each frame's. Stateless: frames run in parallel.
#include "eval/predict/predictor_registry.hpp"

#include "datasets/core/error.hpp"
#include "models/lrf/lrf_file.hpp"
#include "models/lrf/lrf_prediction.hpp"

#include <CLI/CLI.hpp>

namespace hf::predict {

namespace {

class LrfPredictor final : public Predictor {
 public:
  LrfPredictor(std::filesystem::path path, lrf::LrfForest model) : path_(std::move(path)), model_(std::move(model)) {}

  std::string method() const override { return lrf::kLrfKind; }
  nlohmann::json config() const override {
    return {{"model", path_.string()},
            {"segmentation", {{"strategy", model_.settings.segmentation}, {"radius_mm", model_.settings.segment_radius_mm}}},
            {"bandwidth_mm", model_.settings.bandwidth_mm},
            {"ltm", {{"distance", model_.ltm_distance}, {"fingerprint_fnv1a", model_.ltm_fingerprint}}},
            {"training_camera", {{"camera", model_.training_camera.name}, {"fx_px", model_.training_camera.fx_px},
                                 {"fy_px", model_.training_camera.fy_px}}},
            {"model_provenance", model_.provenance.to_json()}};
  }
  std::uint64_t seed() const override { return 0; }
  const datasets::JointLayout& joint_layout(const datasets::JointLayout&) const override { return model_.layout(); }
  bool fingertips_unordered() const override { return false; }
  int part_class_count() const override { return 0; }
  bool stateful() const override { return false; }

  FramePrediction predict(const datasets::Frame& frame, std::size_t) override {
    lrf::LrfPrediction p = lrf::predict_lrf(model_, frame);
    FramePrediction out;
    out.joints = std::move(p.joints);
    out.figures["frames_without_hand"] = p.centroid.valid ? 0 : 1;
    return out;
  }

 private:
  std::filesystem::path path_;
  lrf::LrfForest model_;
};

class LrfFactory final : public PredictorFactory {
 public:
  void add_flags(CLI::App&) override {}
  std::unique_ptr<Predictor> create(const std::filesystem::path& model) const override {
    if (model.empty()) throw core::Error("the Latent Regression Forest needs its model file (--model, from hf-train lrf)");
    return std::make_unique<LrfPredictor>(model, lrf::load_lrf(model));
  }
};

[[maybe_unused]] const bool kRegistered = register_predictor_family(
    {lrf::kLrfKind, "", "Latent Regression Forest (model kind lrf)", [] { return std::make_unique<LrfFactory>(); }});

}  // namespace

}  // namespace hf::predict
