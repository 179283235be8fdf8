// Hierarchical nearest-neighbour retrieval as a Predictor (model kind "retrieval-db", from hf-train
// retrieval): stateful, frames in order on one thread; the temporal state (the previous two poses of
// the blending and the smoothness) is forgotten at each new sequence (the pack's /sequence name) and
// whenever the hand leaves the frame. --retrieval-stage picks how far the search goes (the ablation:
// kdtree, chamfer, blend, refine). A frame without a hand gives no joints (all invalid) and counts in
// retrieval_no_hand_frames; retrieval_query_us sums the search's own time (segmentation to pose);
// retrieval_best_small_real counts the frames whose kd-tree (or chamfer) best is a real small entry.
#include "eval/predict/predictor_registry.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "models/retrieval/retrieval_file.hpp"
#include "models/retrieval/retrieval_search.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <optional>

namespace hf::predict {

namespace {

class RetrievalPredictor final : public Predictor {
 public:
  RetrievalPredictor(std::filesystem::path path, std::unique_ptr<retrieval::RetrievalDatabase> db, retrieval::SearchSettings settings)
      : path_(std::move(path)), db_(std::move(db)), index_(retrieval::build_search_index(*db_)), tracker_(*db_, index_, settings),
        settings_(settings) {
    // Small entries from this index on are real frames (hf-train retrieval --real-pack).
    const nlohmann::json& t = db_->training_data;
    if (t.contains("real") && t["real"].contains("first_small_entry") && t["real"]["first_small_entry"].is_number_unsigned())
      first_real_small_ = t["real"]["first_small_entry"].get<std::size_t>();
  }

  std::string method() const override { return std::string(retrieval::kRetrievalKind) + "-" + retrieval::to_string(settings_.stage); }
  nlohmann::json config() const override {
    return {{"model", path_.string()},
            {"search", settings_.to_json()},
            {"entries", db_->size()},
            {"small_entries", db_->small_size()},
            {"database_camera", db_->camera.name},
            {"model_provenance", db_->provenance.to_json()}};
  }
  std::uint64_t seed() const override { return 0; }
  const datasets::JointLayout& joint_layout(const datasets::JointLayout&) const override { return datasets::canonical_layout(); }
  bool fingertips_unordered() const override { return false; }
  int part_class_count() const override { return 0; }
  bool stateful() const override { return true; }

  void begin_sequence(const std::string&) override { tracker_.reset(); }
  FramePrediction predict(const datasets::Frame& frame, std::size_t) override {
    const auto t0 = std::chrono::steady_clock::now();
    const retrieval::SearchResult r = tracker_.track(frame);
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count();
    FramePrediction p;
    p.joints = datasets::JointPositions(db_->joint_count);
    if (r.hand)
      for (int j = 0; j < db_->joint_count; ++j) {
        for (int a = 0; a < 3; ++a) p.joints.xyz_mm(a, j) = r.centre_mm(a) + r.pose_mm(3 * j + a);
        p.joints.valid[static_cast<std::size_t>(j)] = 1;
      }
    p.figures["retrieval_no_hand_frames"] = r.hand ? 0 : 1;
    p.figures["retrieval_query_us"] = static_cast<std::uint64_t>(us);
    p.figures["retrieval_samples"] = r.samples;
    p.figures["retrieval_best_small_real"] = r.hand && r.best_small >= first_real_small_ ? 1 : 0;  // the kd-tree's best is a real frame
    return p;
  }

 private:
  std::filesystem::path path_;
  std::unique_ptr<retrieval::RetrievalDatabase> db_;
  retrieval::SearchIndex index_;
  retrieval::RetrievalTracker tracker_;
  retrieval::SearchSettings settings_;
  std::size_t first_real_small_ = SIZE_MAX;
};

class RetrievalFactory final : public PredictorFactory {
 public:
  void add_flags(CLI::App& flags) override {
    namespace cli = core::cli;
    flags.add_option("--retrieval-stage", stage_, "how far the search goes: kdtree, chamfer (re-ranking), blend (clusters, temporal weights), refine")
        ->check(CLI::IsMember(retrieval::search_stage_names()));
    flags.add_option("--retrieval-neighbours", s_.neighbours, "K, the kd-tree's neighbours re-ranked by chamfer")->check(cli::in_range(1, 1000));
    flags.add_option("--retrieval-keep", s_.rerank_keep, "R, the best by chamfer that are clustered (at most K)")->check(cli::in_range(1, 1000));
    flags.add_option("--retrieval-clusters", s_.clusters, "M, k-means clusters of the neighbours' poses (at most R)")->check(cli::in_range(1, 100));
    flags.add_option("--retrieval-chamfer-sigma-px", s_.chamfer_sigma_px, "tau of the silhouette likelihood exp(-c^2/2tau^2)")
        ->check(cli::in_range(0.0, 100.0, true));
    flags.add_option("--retrieval-temporal-sigma-mm", s_.temporal_sigma_mm, "sigma of the temporal weight (per-joint distance)")
        ->check(cli::in_range(0.0, 1000.0, true));
    flags.add_option("--retrieval-appearance-weight", s_.appearance_weight,
                     "alpha: re-rank by chamfer + alpha x RMS tiny-depth difference (0: the thesis's chamfer alone)")
        ->check(cli::in_range(0.0, 1000.0));
    flags.add_option("--retrieval-samples", s_.samples_per_cluster, "large-database samples per cluster of the refinement")
        ->check(cli::in_range(1, 1000));
    flags.add_option("--retrieval-smooth-weight", s_.smooth_weight, "omega_smooth of the refinement")->check(cli::in_range(0.0, 1e6));
    flags.add_option("--retrieval-lm-iterations", s_.lm_iterations, "Levenberg-Marquardt iterations of the refinement")->check(cli::in_range(0, 1000));
  }

  std::unique_ptr<Predictor> create(const std::filesystem::path& model) const override {
    if (model.empty()) throw core::Error("hierarchical retrieval needs its database (--model, from hf-train retrieval)");
    retrieval::SearchSettings s = s_;
    s.stage = retrieval::search_stage(stage_);
    s.check("hf-predict --retrieval-*");
    auto db = std::make_unique<retrieval::RetrievalDatabase>(retrieval::load_retrieval_database(model));
    return std::make_unique<RetrievalPredictor>(model, std::move(db), s);
  }

 private:
  std::string stage_ = "refine";
  retrieval::SearchSettings s_;
};

[[maybe_unused]] const bool kRegistered = register_predictor_family(
    {retrieval::kRetrievalKind, "", "hierarchical nearest-neighbour retrieval (model kind retrieval-db)",
     [] { return std::make_unique<RetrievalFactory>(); }});

}  // namespace

}  // namespace hf::predict
