// HSO as a Predictor (model kind "hso", from hf-train hso): per frame the hand segmented with the
// model's segmentation, its centroid, the search of models/hso/hso_search.hpp (N hypotheses, M
// samples per partial pose, the silver energy within the layers) ranked by the rendered golden
// energy (hso_golden_energy.hpp); the chosen pose's 21 canonical joints. Stateless: frames run in
// parallel, each thread with its own renderer; the draws of frame i come from (seed, i), so the
// predictions do not depend on the thread count. Figures: the thread CPU microseconds of the whole
// frame and of the golden energy (its share; CPU time, so that a loaded machine does not inflate
// them), and frames without a segmented hand.
#include "eval/predict/hso_golden_energy.hpp"
#include "eval/predict/predictor_registry.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "models/hso/hso_file.hpp"
#include "models/hso/hso_search.hpp"

#include <CLI/CLI.hpp>
#include <omp.h>
#include <time.h>
#include <optional>

namespace hf::predict {

namespace {
// CPU time of the calling thread, microseconds.
std::uint64_t thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<std::uint64_t>(t.tv_sec) * 1'000'000u + static_cast<std::uint64_t>(t.tv_nsec / 1000);
}

class HsoPredictor final : public Predictor {
 public:
  HsoPredictor(std::filesystem::path path, hso::HsoModel model, hso::SearchSettings search)
      : path_(std::move(path)),
        model_(std::move(model)),
        search_settings_(search),
        kinematics_(std::make_shared<const hand::HandKinematics>(std::make_shared<const hand::HandRig>(hand::load_default_hand_rig()))),
        search_(model_, kinematics_, hand::JointLimits::anatomical()) {
    for (int t = 0; t < omp_get_max_threads(); ++t)
      golden_.push_back(std::make_unique<HsoGoldenEnergy>(kinematics_, search_settings_.golden_truncation_mm));
  }

  std::string method() const override { return hso::kHsoModelKind; }
  nlohmann::json config() const override {
    return {{"model", path_.string()},
            {"search", {{"hypotheses", search_settings_.hypotheses}, {"samples", search_settings_.samples},
                        {"golden_truncation_mm", search_settings_.golden_truncation_mm}}},
            {"segmentation", {{"strategy", model_.settings.segmentation}, {"radius_mm", model_.settings.segment_radius_mm}}},
            {"training_camera", {{"camera", model_.training_camera.name}, {"fx_px", model_.training_camera.fx_px}, {"fy_px", model_.training_camera.fy_px}}},
            {"model_provenance", model_.provenance.to_json()}};
  }
  std::uint64_t seed() const override { return model_.settings.seed; }
  const datasets::JointLayout& joint_layout(const datasets::JointLayout&) const override { return datasets::canonical_layout(); }
  bool fingertips_unordered() const override { return false; }
  int part_class_count() const override { return 0; }
  bool stateful() const override { return false; }

  FramePrediction predict(const datasets::Frame& frame, std::size_t frame_index) override {
    const std::uint64_t t0 = thread_cpu_us();
    const hso::ObservedFrame observed = hso::observe_frame(model_, frame);
    HsoGoldenEnergy& golden = *golden_.at(static_cast<std::size_t>(omp_get_thread_num()));
    std::uint64_t golden_us = 0;
    const hso::SearchResult r = search_.search(observed, search_settings_, model_.settings.seed, frame_index, [&](const hand::HandPose& pose) {
      const std::uint64_t g0 = thread_cpu_us();
      const double e = golden(observed, pose);
      golden_us += thread_cpu_us() - g0;
      return e;
    });
    FramePrediction out;
    out.joints = r.valid ? kinematics_->canonical_joints(r.pose) : datasets::JointPositions(datasets::canonical_layout().size());
    out.figures["frames_without_hand"] = r.valid ? 0 : 1;
    out.figures["hso_frame_cpu_us"] = thread_cpu_us() - t0;
    out.figures["hso_golden_cpu_us"] = golden_us;
    return out;
  }

 private:
  std::filesystem::path path_;
  hso::HsoModel model_;
  hso::SearchSettings search_settings_;
  std::shared_ptr<const hand::HandKinematics> kinematics_;
  hso::HsoSearch search_;
  std::vector<std::unique_ptr<HsoGoldenEnergy>> golden_;
};

class HsoFactory final : public PredictorFactory {
 public:
  void add_flags(CLI::App& flags) override {
    namespace cli = core::cli;
    namespace range = hso::range;
    flags.add_option("--hso-hypotheses", hypotheses_, "HSO: full hypotheses N ranked by the golden energy (default: the model's)")
        ->check(cli::in_range(range::kHypotheses.lo, range::kHypotheses.hi));
    flags.add_option("--hso-samples", samples_, "HSO: samples M per partial pose, the silver-best kept (default: the model's)")
        ->check(cli::in_range(range::kSamples.lo, range::kSamples.hi));
  }
  std::unique_ptr<Predictor> create(const std::filesystem::path& model) const override {
    if (model.empty()) throw core::Error("HSO needs its model file (--model, from hf-train hso)");
    hso::HsoModel m = hso::load_hso_model(model);
    hso::SearchSettings s = m.settings.search;
    if (hypotheses_) s.hypotheses = *hypotheses_;
    if (samples_) s.samples = *samples_;
    hso::validate_search(s, "hf-predict --hso-*");
    return std::make_unique<HsoPredictor>(model, std::move(m), s);
  }

 private:
  std::optional<int> hypotheses_, samples_;
};

[[maybe_unused]] const bool kRegistered = register_predictor_family(
    {hso::kHsoModelKind, "", "hierarchical sampling optimisation (model kind hso)", [] { return std::make_unique<HsoFactory>(); }});

}  // namespace

}  // namespace hf::predict
