// The per-pixel hand-part forest as a Predictor (model kind "hand-part-rdf", from hf-train rdf):
// label every hand pixel of a frame (or a random subset), through the model's depth-gated posterior
// filter when it has one, and turn the labels into joints by per-part mean shift and the model's
// part-to-joint regressor. The probes are rescaled from the model's training camera to each frame's
// (models/forest/hand_parts/probe_ratios.hpp); the effective configuration reports the training
// camera and the ratios of every frame camera it met. Stateless: frames run in parallel; the only
// shared state is that record of cameras, under a mutex, which no prediction reads.
#include "eval/predict/predictor_registry.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/setting_limits.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/forest/hand_parts/part_mean_shift.hpp"
#include "models/segmentation/hand_region.hpp"

#include <CLI/CLI.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <tuple>

namespace hf::predict {

namespace {
nlohmann::json segmentation_json(const segmentation::HandRegionSettings& s) {
  nlohmann::json j{{"strategy", segmentation::to_string(s.strategy)}};
  if (s.strategy == segmentation::HandRegionStrategy::kAllValid) return j;
  j["radius_mm"] = s.radius_mm;
  if (s.strategy == segmentation::HandRegionStrategy::kJointRadius) return j;
  j["depth_step_mm"] = s.depth_step_mm;
  j["depth_extent_mm"] = s.depth_extent_mm;
  j["min_component_px"] = s.min_component_px;
  if (s.strategy == segmentation::HandRegionStrategy::kBottomEdge) j["bottom_rows"] = s.bottom_rows;
  return j;
}

class HandPartForestPredictor final : public Predictor {
 public:
  HandPartForestPredictor(std::filesystem::path model_path, forest::HandPartForest model, forest::LabellingSettings labelling,
                          forest::MeanShiftSettings mean_shift)
      : model_path_(std::move(model_path)), model_(std::move(model)), labelling_(labelling), mean_shift_(mean_shift) {}

  std::string method() const override { return forest::kHandPartForestKind; }
  nlohmann::json config() const override {
    return {{"model", model_path_.string()},
            {"segmentation", segmentation_json(labelling_.segmentation)},
            {"max_pixels", labelling_.max_pixels},
            {"posterior_filter", {{"radius_mm", labelling_.filter.radius_mm}, {"depth_gate_mm", labelling_.filter.depth_gate_mm}}},
            {"mean_shift",
             {{"bandwidth_mm", mean_shift_.bandwidth_mm},
              {"min_probability", mean_shift_.min_probability},
              {"seeds", mean_shift_.seeds},
              {"max_iterations", mean_shift_.max_iterations}}},
            {"probe_rescaling", probe_rescaling()},
            {"model_provenance", model_.provenance.to_json()}};
  }
  std::uint64_t seed() const override { return labelling_.seed; }
  const datasets::JointLayout& joint_layout(const datasets::JointLayout&) const override { return datasets::canonical_layout(); }
  bool fingertips_unordered() const override { return false; }
  int part_class_count() const override { return model_.class_count(); }
  bool stateful() const override { return false; }

  FramePrediction predict(const datasets::Frame& frame, std::size_t frame_index) override {
    {
      std::lock_guard lock(cameras_mutex_);
      ++frames_per_camera_[{frame.camera.name, frame.camera.fx_px, frame.camera.fy_px}];
    }
    forest::FrameLabelling l = forest::label_frame(model_, frame, labelling_, frame_index);
    FramePrediction p;
    p.joints = model_.joints.apply(forest::part_modes(l, frame, mean_shift_));
    p.parts = FramePartLabels{std::move(l.image), std::move(l.pixel), std::nullopt};
    if (labelling_.filter.enabled()) p.parts->before_filter = std::move(l.forest_label);
    return p;
  }

 private:
  // {"training_camera": name and focal lengths, or null for a format-version-1 model (probes not
  // rescaled), "frame_cameras": [{camera, fx_px, fy_px, ratio_x, ratio_y, frames}] in name order}.
  nlohmann::json probe_rescaling() const {
    nlohmann::json r;
    const auto& t = model_.training_camera;
    r["training_camera"] = t ? nlohmann::json{{"camera", t->name}, {"fx_px", t->fx_px}, {"fy_px", t->fy_px}} : nlohmann::json();
    r["frame_cameras"] = nlohmann::json::array();
    std::lock_guard lock(cameras_mutex_);
    for (const auto& [key, frames] : frames_per_camera_) {
      datasets::Camera c;
      std::tie(c.name, c.fx_px, c.fy_px) = key;
      const forest::ProbeRatios ratio = model_.probe_ratios_for(c);
      r["frame_cameras"].push_back(
          {{"camera", c.name}, {"fx_px", c.fx_px}, {"fy_px", c.fy_px}, {"ratio_x", ratio.x}, {"ratio_y", ratio.y}, {"frames", frames}});
    }
    return r;
  }

  std::filesystem::path model_path_;
  forest::HandPartForest model_;
  forest::LabellingSettings labelling_;
  forest::MeanShiftSettings mean_shift_;
  mutable std::mutex cameras_mutex_;
  std::map<std::tuple<std::string, double, double>, std::uint64_t> frames_per_camera_;  // (name, fx, fy) -> frames
};

class HandPartForestFactory final : public PredictorFactory {
 public:
  void add_flags(CLI::App& flags) override {
    namespace cli = core::cli;
    flags.add_option("--max-pixels", labelling_.max_pixels, "classify a random subset of this many hand pixels per frame (0 = all)")
        ->check(cli::in_range(0, 100'000'000));
    flags.add_option("--seed", labelling_.seed, "seed of the pixel subset")->check(cli::in_range(std::uint64_t{0}, core::kMaxSeed));
    flags.add_option("--segmentation", segmentation_,
                     "which pixels are the hand (models/segmentation/hand_region.hpp): all-valid, joint-radius (reads the "
                     "ground truth), nearest-component, bottom-edge (egocentric); default: the model's (joint-radius when it "
                     "has a segment radius, else all-valid)")
        ->check(CLI::IsMember(segmentation::hand_region_strategy_names()));
    flags.add_option("--segment-radius-mm", segment_radius_mm_,
                     "the segmentation's radius: around the joints' centre (joint-radius; 0 = every valid pixel, as "
                     "all-valid), the nearest point (nearest-component) or the far end (bottom-edge); default: the "
                     "model's for joint-radius, 250 for the others")
        ->check(cli::in_range(0.0, 2000.0));
    flags.add_option("--filter-radius-mm", filter_radius_mm_,
                     "radius of the depth-gated posterior filter before the argmax, 0 = off (default: the model's)")
        ->check(cli::in_range(0.0, 200.0));
    flags.add_option("--filter-depth-gate-mm", filter_depth_gate_mm_, "the filter's depth gate, > 0 (default: the model's)")
        ->check(cli::in_range(0.0, 2000.0, true));
    flags.add_option("--bandwidth-mm", mean_shift_.bandwidth_mm, "mean-shift kernel bandwidth, > 0 (default 20)")
        ->check(cli::in_range(0.0, 1000.0, true));
    flags.add_option("--min-probability", mean_shift_.min_probability,
                     "points below this part probability are left out of the mean shift (default 0.2)")
        ->check(cli::in_range(0.0, 1.0));
  }

  std::unique_ptr<Predictor> create(const std::filesystem::path& model) const override {
    if (model.empty()) throw core::Error("the hand-part forest needs its model file (--model, from hf-train rdf)");
    forest::HandPartForest forest = forest::load_hand_part_forest(model);
    forest::LabellingSettings labelling = labelling_;
    labelling.segmentation = segmentation_settings(forest.settings.segment_radius_mm);
    labelling.filter = forest.settings.posterior_filter();
    if (filter_radius_mm_) labelling.filter.radius_mm = *filter_radius_mm_;
    if (filter_depth_gate_mm_) labelling.filter.depth_gate_mm = *filter_depth_gate_mm_;
    return std::make_unique<HandPartForestPredictor>(model, std::move(forest), labelling, mean_shift_);
  }

 private:
  // The model's own crop (joint-radius at its radius, or all-valid) unless --segmentation picks another.
  segmentation::HandRegionSettings segmentation_settings(double model_radius_mm) const {
    segmentation::HandRegionSettings s;
    const double radius = segment_radius_mm_.value_or(segmentation_.empty() ? model_radius_mm : 250.0);
    s.strategy = segmentation_.empty() ? (radius > 0 ? segmentation::HandRegionStrategy::kJointRadius
                                                     : segmentation::HandRegionStrategy::kAllValid)
                                       : segmentation::hand_region_strategy(segmentation_);
    if (s.strategy == segmentation::HandRegionStrategy::kJointRadius && radius == 0)
      s.strategy = segmentation::HandRegionStrategy::kAllValid;  // radius 0: every valid pixel, as before
    if (s.strategy != segmentation::HandRegionStrategy::kAllValid) {
      s.radius_mm = radius;
      s.check("--segmentation");
    }
    return s;
  }

  forest::LabellingSettings labelling_;
  std::string segmentation_;
  std::optional<double> segment_radius_mm_, filter_radius_mm_, filter_depth_gate_mm_;
  forest::MeanShiftSettings mean_shift_;
};

[[maybe_unused]] const bool kRegistered = register_predictor_family(
    {forest::kHandPartForestKind, "", "hand-part forest (model kind hand-part-rdf)",
     [] { return std::make_unique<HandPartForestFactory>(); }});

}  // namespace

}  // namespace hf::predict
