#include "models/forest/hand_parts/hand_part_forest_trainer.hpp"

#include "datasets/core/error.hpp"
#include "models/forest/hand_parts/hand_part_training_context.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::forest {

TreeTrainerSettings tree_trainer_settings(const RdfSettings& s) {
  TreeTrainerSettings t;
  t.stop.max_depth = s.max_depth;
  t.stop.min_samples_to_split = static_cast<std::uint64_t>(s.min_samples_to_split);
  t.stop.min_samples_per_child = static_cast<std::uint64_t>(s.min_samples_per_child);
  t.stop.min_gain = s.min_gain_bits;
  t.candidate_features = s.candidate_features;
  t.candidate_thresholds = s.candidate_thresholds;
  t.max_scoring_samples = static_cast<std::uint32_t>(s.max_scoring_samples);
  t.seed = s.seed;
  return t;
}

HandPartForest train_hand_part_forest(const PixelTrainingSet& set, const RdfSettings& settings,
                                      RdfTrainingReport* report, core::Progress* progress) {
  settings.validate("rdf settings");
  if (set.sample_count() == 0) throw core::Error("rdf training: no labelled hand pixel in the training frames");
  check_training_camera(set.training_camera, "rdf training");
  const int C = settings.class_count();
  const std::vector<std::uint64_t> counts = set.class_counts(C);
  const HandPartTrainingContext ctx(set, C, settings.offset_radius_px_m,
                                    settings.balance_classes ? inverse_frequency_weights(counts) : std::vector<double>{},
                                    settings.unary_fraction);
  const TreeTrainerSettings ts = tree_trainer_settings(settings);
  const std::size_t n_images = set.images.size();
  const std::size_t bag = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(settings.bag_fraction * n_images)));

  HandPartForest forest;
  forest.settings = settings;
  forest.training_camera = set.training_camera;
  std::size_t peak = 0;
  for (int t = 0; t < settings.trees; ++t) {
    core::RandomStream rng = core::RandomStream::derive(settings.seed, t, core::StreamPurpose::kBagging, 0);
    std::vector<std::uint32_t> samples;
    for (std::size_t k = 0; k < bag; ++k) {
      const std::size_t i = rng.below(n_images);
      for (std::uint32_t s = set.first_sample[i]; s < set.first_sample[i + 1]; ++s) samples.push_back(s);
    }
    auto tree = train_tree(ctx, std::move(samples), ts, static_cast<std::uint64_t>(t), progress);
    peak = std::max(peak, tree.peak_working_bytes);
    forest.leaf_offset.push_back(static_cast<std::int32_t>(forest.leaf_count()));
    for (const ClassHistogram& h : tree.leaf_statistics) {
      const double total = weighted_count(h, C, ctx.class_weights());
      for (int c = 0; c < C; ++c) {
        const double w = ctx.class_weights().empty() ? 1.0 : ctx.class_weights()[c];
        forest.leaf_posterior.push_back(total > 0 ? static_cast<float>(w * h.count(c) / total) : 0.0f);
      }
    }
    forest.trees.push_back(std::move(tree.table));
    forest.levels.push_back(std::move(tree.levels));
  }
  forest.joints.fit(set.part_centres, set.canonical_joints);
  forest.prepare_inference();
  if (report) {
    report->images = n_images;
    report->samples = set.sample_count();
    report->class_counts = counts;
    report->training_set_bytes = set.memory_bytes();
    report->peak_working_bytes = peak;
    report->model_bytes = forest.memory_bytes();
  }
  return forest;
}

}  // namespace hf::forest
