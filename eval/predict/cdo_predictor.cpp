// The CDO model-fitting tracker as a Predictor (model kind "cdo-tracker", from hf-train cdo):
// stateful, frames in order on one thread, the state forgotten at each new sequence. Its model file
// (models/cdo/cdo_tracker_file.hpp) names the pixel forest that labels the cloud and holds every
// setting; flags here override the solver's iteration counts. A frame without a hand gives no
// joints (all invalid) and counts in the figure cdo_no_hand_frames; hf-eval scores it as a miss.
// --cdo-force-failure-at K (the recovery experiment, paper Fig. 13): before frame K of every
// sequence (counted from 0) the tracker's state is replaced by the tracked hand turned by
// --cdo-failure-roll-deg about the optical axis (models/cdo/forced_failure.hpp); a sequence with no
// state at that frame (no hand) is left alone. The figure cdo_forced_failures counts them.
#include "eval/predict/predictor_registry.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "models/cdo/cdo_tracker.hpp"
#include "models/cdo/cdo_tracker_file.hpp"
#include "models/cdo/forced_failure.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"

#include <CLI/CLI.hpp>
#include <optional>

namespace hf::predict {

namespace {

struct ForcedFailure {
  std::optional<std::size_t> frame;  // of each sequence
  double roll_deg = 90;
};

class CdoPredictor final : public Predictor {
 public:
  CdoPredictor(std::filesystem::path model_path, cdo::CdoTrackerModel model, std::shared_ptr<const forest::HandPartForest> forest,
               std::shared_ptr<const hand::HandKinematics> kinematics, ForcedFailure failure)
      : model_path_(std::move(model_path)), model_(std::move(model)), forest_provenance_(forest->provenance.to_json()),
        tracker_(std::move(kinematics), std::move(forest), model_.settings), failure_(failure) {}

  std::string method() const override { return cdo::kCdoTrackerKind; }
  nlohmann::json config() const override {
    return {{"model", model_path_.string()},
            {"forest_model", model_.forest_model.string()},
            {"settings", tracker_.settings().to_json()},
            {"hand_depth_extent_mm", model_.hand_depth_extent_mm},
            {"model_provenance", model_.provenance.to_json()},
            {"forest_provenance", forest_provenance_},
            {"force_failure_at_frame", failure_.frame ? nlohmann::json(*failure_.frame) : nlohmann::json(nullptr)},
            {"failure_roll_deg", failure_.roll_deg}};
  }
  std::uint64_t seed() const override { return tracker_.settings().cloud.seed; }
  const datasets::JointLayout& joint_layout(const datasets::JointLayout&) const override { return datasets::canonical_layout(); }
  bool fingertips_unordered() const override { return false; }
  int part_class_count() const override { return 0; }
  bool stateful() const override { return true; }

  void begin_sequence(const std::string&) override {
    tracker_.reset();
    frame_in_sequence_ = 0;
  }
  FramePrediction predict(const datasets::Frame& frame, std::size_t frame_index) override {
    const bool force = failure_.frame && frame_in_sequence_++ == *failure_.frame && tracker_.state();
    if (force) tracker_.set_state(cdo::turned_about_view_axis(*tracker_.state(), failure_.roll_deg));
    const cdo::TrackedFrame t = tracker_.track(frame, frame_index);
    FramePrediction p;
    p.figures["cdo_forced_failures"] = force ? 1 : 0;
    p.joints = t.joints;
    p.figures["cdo_no_hand_frames"] = t.hand ? 0 : 1;
    p.figures["cdo_reinitialised_frames"] = t.reinitialised ? 1 : 0;
    p.figures["cdo_points"] = t.points;
    return p;
  }

 private:
  std::filesystem::path model_path_;
  cdo::CdoTrackerModel model_;
  nlohmann::json forest_provenance_;
  cdo::CdoTracker tracker_;
  ForcedFailure failure_;
  std::size_t frame_in_sequence_ = 0;
};

class CdoFactory final : public PredictorFactory {
 public:
  void add_flags(CLI::App& flags) override {
    namespace cli = core::cli;
    flags.add_option("--cdo-substeps", substeps_, "CDO time steps per frame (default: the tracker file's)")->check(cli::in_range(1, 200));
    flags.add_option("--cdo-iterations", iterations_, "CDO Gauss-Seidel sweeps per time step (default: the tracker file's)")
        ->check(cli::in_range(1, 200));
    flags.add_option("--cdo-force-failure-at", failure_.frame,
                     "recovery experiment: before this frame of every sequence (from 0), turn the tracked hand by --cdo-failure-roll-deg")
        ->check(cli::in_range(std::size_t{0}, std::size_t{10000000}));
    flags.add_option("--cdo-failure-roll-deg", failure_.roll_deg, "the forced failure's turn about the optical axis (default 90)")
        ->check(cli::in_range(-180.0, 180.0));
  }

  std::unique_ptr<Predictor> create(const std::filesystem::path& model) const override {
    if (model.empty()) throw core::Error("the CDO tracker needs its tracker file (--model, from hf-train cdo)");
    cdo::CdoTrackerModel m = cdo::load_cdo_tracker(model);
    if (substeps_) m.settings.solver.substeps_per_frame = *substeps_;
    if (iterations_) m.settings.solver.iterations_per_substep = *iterations_;
    auto forest = std::make_shared<const forest::HandPartForest>(forest::load_hand_part_forest(m.forest_model));
    auto kinematics = std::make_shared<const hand::HandKinematics>(std::make_shared<const hand::HandRig>(hand::load_default_hand_rig()));
    return std::make_unique<CdoPredictor>(model, std::move(m), std::move(forest), std::move(kinematics), failure_);
  }

 private:
  std::optional<int> substeps_, iterations_;
  ForcedFailure failure_;
};

[[maybe_unused]] const bool kRegistered = register_predictor_family(
    {cdo::kCdoTrackerKind, "", "CDO model-fitting tracker (model kind cdo-tracker)", [] { return std::make_unique<CdoFactory>(); }});

}  // namespace

}  // namespace hf::predict
