#include "models/hso/hso_trainer.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/random_stream.hpp"
#include "models/forest/engine/tree_trainer.hpp"
#include "models/hso/hso_context.hpp"
#include "models/hso/leaf_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hf::hso {

namespace {
forest::TreeTrainerSettings trainer_settings(const HsoSettings& s) {
  forest::TreeTrainerSettings t;
  t.stop.max_depth = s.max_depth;
  t.stop.min_samples_to_split = static_cast<std::uint64_t>(s.min_samples_to_split);
  t.stop.min_samples_per_child = static_cast<std::uint64_t>(s.min_samples_per_child);
  t.stop.min_gain = s.min_gain_mm2;
  t.candidate_features = s.candidate_features;
  t.candidate_thresholds = s.candidate_thresholds;
  t.seed = s.seed;
  return t;
}

// The mixtures of one tree's leaves from the bagged samples that reach them.
template <std::size_t D>
void add_leaf_mixtures(const PartialPoseContext<D>& ctx, const forest::TreeTable<forest::DepthDifferenceFeature>& tree,
                       const std::vector<std::uint32_t>& bag, const PartialPoseSamples& samples, bool quaternion,
                       const HsoSettings& settings, PartialPoseForest& out) {
  std::vector<std::int32_t> leaf_of(bag.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < bag.size(); ++k)
    leaf_of[k] = tree.find_leaf([&](const forest::DepthDifferenceFeature& f) { return ctx.response(f, bag[k]); });
  std::vector<std::vector<std::uint32_t>> members(static_cast<std::size_t>(tree.leaf_count));
  for (std::size_t k = 0; k < bag.size(); ++k) members[leaf_of[k]].push_back(bag[k]);
  const int dz = samples.zeta_dims, dt = samples.theta_dims;
  const LeafClustering clustering{settings.bandwidth_mm, settings.max_clusters};
  std::vector<std::vector<LeafCluster>> clusters(members.size());
#pragma omp parallel for schedule(dynamic)
  for (std::size_t l = 0; l < members.size(); ++l) {
    if (members[l].empty()) continue;  // the engine never makes an empty leaf; kept total for safety
    std::vector<float> z, th;
    for (std::uint32_t s : members[l]) {
      z.insert(z.end(), samples.zeta_mm.begin() + std::size_t{s} * dz, samples.zeta_mm.begin() + std::size_t{s + 1} * dz);
      th.insert(th.end(), samples.theta.begin() + std::size_t{s} * dt, samples.theta.begin() + std::size_t{s + 1} * dt);
    }
    clusters[l] = cluster_leaf(z, th, dz, dt, quaternion, clustering);
  }
  for (const auto& leaf : clusters) {
    for (const LeafCluster& c : leaf) {
      out.cluster_weight.push_back(c.weight);
      out.cluster_zeta_mm.insert(out.cluster_zeta_mm.end(), c.zeta_mm.begin(), c.zeta_mm.end());
      out.cluster_theta_mean.insert(out.cluster_theta_mean.end(), c.theta_mean.begin(), c.theta_mean.end());
      out.cluster_theta_std.insert(out.cluster_theta_std.end(), c.theta_std.begin(), c.theta_std.end());
    }
    out.leaf_first_cluster.push_back(static_cast<std::int32_t>(out.cluster_weight.size()));
  }
}

template <std::size_t D>
PartialPoseForest grow_forest(const HsoTrainingSet& set, int p, const HsoSettings& settings, core::Progress* progress) {
  const PartialPoseSamples& samples = set.partial[p];
  const PartialPoseContext<D> ctx(set, samples, settings.offset_radius_px_m, settings.unary_fraction);
  const forest::TreeTrainerSettings ts = trainer_settings(settings);
  PartialPoseForest out;
  out.zeta_dims = samples.zeta_dims, out.theta_dims = samples.theta_dims;
  out.leaf_first_cluster.push_back(0);
  const std::size_t n_images = set.images.size();
  const std::size_t bag = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(settings.bag_fraction * n_images)));
  for (int t = 0; t < settings.trees; ++t) {
    const auto tree_index = static_cast<std::uint64_t>(1000 * p + t);
    core::RandomStream rng = core::RandomStream::derive(settings.seed, tree_index, core::StreamPurpose::kBagging, 0);
    std::vector<std::uint32_t> in_bag;
    for (std::size_t k = 0; k < bag; ++k) {
      const std::size_t i = rng.below(n_images);
      for (std::uint32_t s = samples.first_sample[i]; s < samples.first_sample[i + 1]; ++s) in_bag.push_back(s);
    }
    auto tree = forest::train_tree(ctx, in_bag, ts, tree_index, progress);
    out.leaf_offset.push_back(static_cast<std::int32_t>(out.leaf_count()));
    add_leaf_mixtures(ctx, tree.table, in_bag, samples, p == 1, settings, out);
    tree.table.shrink_to_fit();
    out.trees.push_back(std::move(tree.table));
    out.levels.push_back(std::move(tree.levels));
  }
  return out;
}
}  // namespace

HsoModel train_hso_model(const HsoTrainingSet& set, const HsoSettings& settings, core::Progress* progress) {
  settings.validate("HSO settings");
  if (set.images.empty()) throw core::Error("HSO training: no frame with a segmented hand and a label pose");
  forest::check_training_camera(set.training_camera, "HSO training");
  HsoModel m;
  m.settings = settings;
  m.training_camera = set.training_camera;
  for (int p = 0; p < kPartialPoseCount; ++p) {
    switch (set.partial[p].zeta_dims) {
      case 3: m.forests[p] = grow_forest<3>(set, p, settings, progress); break;
      case 6: m.forests[p] = grow_forest<6>(set, p, settings, progress); break;
      case 15: m.forests[p] = grow_forest<15>(set, p, settings, progress); break;
      default: throw core::Error(fmt::format("HSO training: partial pose {} has {} offset dimensions", p, set.partial[p].zeta_dims));
    }
  }
  return m;
}

}  // namespace hf::hso
