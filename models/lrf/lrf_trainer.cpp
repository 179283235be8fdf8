#include "models/lrf/lrf_trainer.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "datasets/core/random_stream.hpp"
#include "models/forest/engine/regression_leaf.hpp"
#include "models/forest/engine/tree_trainer.hpp"
#include "models/lrf/division_graft.hpp"
#include "models/lrf/stage_context.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hf::lrf {

namespace {
using forest::DepthDifferenceFeature;

forest::TreeTrainerSettings stage_trainer_settings(const LrfSettings& s) {
  forest::TreeTrainerSettings t;
  t.stop.max_depth = s.max_depth;
  t.stop.min_samples_to_split = static_cast<std::uint64_t>(s.min_samples_to_split);
  t.stop.min_samples_per_child = static_cast<std::uint64_t>(s.min_samples_per_child);
  t.stop.min_gain = s.division_gain_mm2;  // the division threshold of §4.2
  t.candidate_features = s.candidate_features;
  t.candidate_thresholds = s.candidate_thresholds;
  t.max_scoring_samples = static_cast<std::uint32_t>(s.max_scoring_samples);
  t.seed = s.seed;
  return t;
}

// The engine's tree index of a stage and of the error layers below one of its division nodes: the
// key of their candidates' streams, distinct for every (tree, vertex, division).
std::uint64_t stage_key(int tree, int vertex) { return (static_cast<std::uint64_t>(tree) << 24) | static_cast<std::uint64_t>(vertex); }
std::uint64_t error_key(int tree, int vertex, std::int32_t division) {
  return (std::uint64_t{1} << 62) | (stage_key(tree, vertex) << 24) | static_cast<std::uint64_t>(division);
}

// Samples of vertex v in the bag's frames whose subset passes `take`: per frame 1 + jitter_copies points,
// the vertex's position and jittered copies (stream (seed, tree·V + v, kLrfStageJitter, 2 bag slot + phase)).
template <typename Take>
StageSamples stage_samples(const LrfTrainingSet& set, const std::vector<Eigen::Matrix3Xd>& positions, const std::vector<std::uint32_t>& bag,
                           const latent_tree::LatentTreeModel& ltm, int tree, int v, int phase, const LrfSettings& s, Take take) {
  StageSamples out;
  const auto& vx = ltm.vertex(v);
  const std::uint64_t group = static_cast<std::uint64_t>(tree) * ltm.vertex_count() + v;
  for (std::size_t k = 0; k < bag.size(); ++k) {
    const LrfFrame& f = set.frames[bag[k]];
    if (!take(f.subset)) continue;
    const Eigen::Matrix3Xd& p = positions[bag[k]];
    core::RandomStream rng = core::RandomStream::derive(s.seed, group, core::StreamPurpose::kLrfStageJitter, 2 * k + phase);
    for (int c = 0; c <= s.jitter_copies; ++c) {
      Eigen::Vector3d ref = p.col(v);
      if (c > 0)
        for (int a = 0; a < 3; ++a) ref[a] += rng.uniform(-s.jitter_mm, s.jitter_mm);
      const Eigen::Vector3d uvd = f.camera.xyz_to_uvd(ref);
      std::array<float, kDivisionDimensions> y{};
      for (int ch = 0; ch < 2; ++ch)
        for (int a = 0; a < 3; ++a) y[3 * ch + a] = static_cast<float>(p(a, vx.children[ch]) - ref[a]);
      out.frame.push_back(bag[k]);
      out.centre.push_back(pose_regression::feature_centre(uvd.head<2>(), f.rho0_mm.z(), f.ratios));
      out.target_mm.push_back(y);
    }
  }
  return out;
}

std::vector<std::uint32_t> all_samples(std::size_t n) {
  std::vector<std::uint32_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint32_t>(i);
  return v;
}

std::vector<float> division_means(const std::vector<forest::RegressionStatistics<kDivisionDimensions>>& leaves) {
  std::vector<float> out;
  for (const auto& st : leaves) {
    const auto leaf = forest::regression_leaf(st);
    out.insert(out.end(), leaf.mean.begin(), leaf.mean.end());
  }
  return out;
}

struct StageResult {
  LrfStage stage;
  std::size_t samples = 0, validation = 0;
};

// Algorithm 1, steps 2 and 3, for vertex v of tree t.
StageResult train_stage(const LrfTrainingSet& set, const std::vector<Eigen::Matrix3Xd>& positions, const std::vector<std::uint32_t>& bag,
                        const latent_tree::LatentTreeModel& ltm, int depth, int subsets, int t, int v, const LrfSettings& s) {
  StageResult r;
  r.stage.vertex = v;
  const int last_training_subset = std::min(depth, subsets - 1);
  const StageSamples train = stage_samples(set, positions, bag, ltm, t, v, 0, s, [&](int d) { return d <= last_training_subset; });
  r.samples = train.size();
  const forest::TreeTrainerSettings ts = stage_trainer_settings(s);
  if (train.size() == 0) {
    // No frame of the bag in S_0 … S_d: one division node at the mean offsets of all the bag's frames.
    const StageSamples any = stage_samples(set, positions, bag, ltm, t, v, 0, s, [](int) { return true; });
    const StageContext ctx(set, any, s.offset_radius_px_m, s.unary_fraction);
    forest::TreeTrainerSettings root_only = ts;
    root_only.stop.max_depth = 0;
    auto tree = forest::train_tree(ctx, all_samples(any.size()), root_only, stage_key(t, v));
    r.stage.table = std::move(tree.table);
    r.stage.division_mm = division_means(tree.leaf_statistics);
    return r;
  }
  const StageContext ctx(set, train, s.offset_radius_px_m, s.unary_fraction);
  auto tree = forest::train_tree(ctx, all_samples(train.size()), ts, stage_key(t, v));
  r.stage.table = std::move(tree.table);
  r.stage.division_mm = division_means(tree.leaf_statistics);

  const int validation_subset = depth + 1;
  if (!s.error_regressor || s.error_layers == 0 || validation_subset >= subsets) return r;
  StageSamples val = stage_samples(set, positions, bag, ltm, t, v, 1, s, [&](int d) { return d == validation_subset; });
  r.validation = val.size();
  // Residuals at the division node each validation sample reaches, grouped by division node.
  const StageContext val_ctx(set, val, s.offset_radius_px_m, s.unary_fraction);
  std::vector<std::vector<std::uint32_t>> at(static_cast<std::size_t>(r.stage.table.leaf_count));
  for (std::uint32_t i = 0; i < val.size(); ++i) {
    const std::int32_t l = r.stage.table.find_leaf([&](const DepthDifferenceFeature& f) { return val_ctx.response(f, i); });
    const float* mean = r.stage.division(l);
    for (std::size_t d = 0; d < kDivisionDimensions; ++d) val.target_mm[i][d] -= mean[d];
    at[l].push_back(i);
  }
  forest::TreeTrainerSettings es = ts;
  es.stop.max_depth = s.error_layers;
  es.stop.min_gain = 0;  // every split that lowers the residual variance
  std::vector<DivisionGraft> grafts;
  for (std::int32_t l = 0; l < r.stage.table.leaf_count; ++l) {
    if (at[l].size() < static_cast<std::size_t>(s.error_min_samples)) continue;
    auto layers = forest::train_tree(val_ctx, at[l], es, error_key(t, v, l));
    DivisionGraft g;
    g.division = l;
    g.layers = std::move(layers.table);
    g.division_mm = division_means(layers.leaf_statistics);
    const float* mean = r.stage.division(l);
    for (std::size_t k = 0; k < g.division_mm.size(); ++k) g.division_mm[k] += mean[k % kDivisionDimensions];
    grafts.push_back(std::move(g));
  }
  graft_divisions(r.stage, grafts);
  return r;
}
}  // namespace

int subset_count(const latent_tree::LatentTreeModel& ltm, const LrfSettings& settings) {
  if (settings.subsets > 0) return settings.subsets;
  const std::vector<int> depth = vertex_depths(ltm);
  int levels = 0;
  for (int v : stage_vertices(ltm)) levels = std::max(levels, depth[v] + 1);
  return levels + 1;
}

LrfForest train_lrf(const LrfTrainingSet& set, const latent_tree::LatentTreeModel& ltm, const LrfSettings& settings,
                    LrfTrainingReport* report) {
  settings.validate("LRF settings");
  if (set.frames.empty()) throw core::Error("LRF training: no frame with a segmented hand and valid joints");
  if (set.joint_count != ltm.joint_count())
    throw core::Error(fmt::format("LRF training: the frames have {} joints, the latent tree model {}", set.joint_count, ltm.joint_count()));
  forest::check_training_camera(set.training_camera, "LRF training");
  LrfForest f;
  f.settings = settings;
  f.ltm = ltm;
  f.joint_layout = set.joint_layout;
  f.joint_count = set.joint_count;
  f.subsets = set.subsets;
  f.training_camera = set.training_camera;

  // Every vertex's position in every frame: the joints, ρ0 at the root, latent vertices at the mean
  // of their observable descendants (latent_tree_model.hpp).
  std::vector<Eigen::Matrix3Xd> positions(set.frames.size());
  for (std::size_t i = 0; i < set.frames.size(); ++i) positions[i] = ltm.vertex_positions(set.frames[i].joints_mm, set.frames[i].rho0_mm);

  const std::size_t n = set.frames.size();
  const std::size_t bag_size = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(settings.bag_fraction * n)));
  std::vector<std::vector<std::uint32_t>> bags(settings.trees);
  for (int t = 0; t < settings.trees; ++t) {
    core::RandomStream rng = core::RandomStream::derive(settings.seed, t, core::StreamPurpose::kBagging, 0);
    for (std::size_t k = 0; k < bag_size; ++k) bags[t].push_back(static_cast<std::uint32_t>(rng.below(n)));
  }
  const std::vector<int> stages = stage_vertices(ltm), depth = vertex_depths(ltm);
  const std::size_t S = stages.size(), jobs = static_cast<std::size_t>(settings.trees) * S;
  std::vector<StageResult> results(jobs);
  core::ParallelFailures failures;
#pragma omp parallel for schedule(dynamic)
  for (std::size_t job = 0; job < jobs; ++job) {
    failures.run(job, [&] {
      const int t = static_cast<int>(job / S), v = stages[job % S];
      results[job] = train_stage(set, positions, bags[t], ltm, depth[v], set.subsets, t, v, settings);
    });
  }
  failures.rethrow();
  LrfTrainingReport rep;
  rep.frames = n;
  f.trees.resize(settings.trees);
  for (std::size_t job = 0; job < jobs; ++job) {
    StageResult& r = results[job];
    rep.stage_samples += r.samples, rep.validation_samples += r.validation;
    rep.split_nodes += r.stage.table.split_count(), rep.error_split_nodes += static_cast<std::size_t>(r.stage.error_split_nodes);
    rep.division_nodes += static_cast<std::size_t>(r.stage.table.leaf_count);
    r.stage.table.shrink_to_fit();
    f.trees[job / S].stages.push_back(std::move(r.stage));
  }
  if (report) *report = rep;
  return f;
}

}  // namespace hf::lrf
