#include "train/rdf_training_run.hpp"

#include "datasets/hand_parts.hpp"
#include "datasets/pack_list.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"

#include <chrono>
#include <fmt/format.h>

namespace hf::train {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

RdfTrainingSummary run_rdf_training(const RdfTrainingJob& job) {
  job.settings.validate(job.config_file.empty() ? "rdf settings" : job.config_file);
  RdfTrainingSummary s;
  auto t0 = std::chrono::steady_clock::now();
  const datasets::PackList data(job.data);
  forest::PixelTrainingSet set;
  {
    core::Progress p("reading frames", data.size());
    set = forest::build_pixel_training_set(data, job.settings.pixel_sampling(), job.settings.seed, &p);
  }
  s.load_seconds = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  forest::HandPartForest f;
  {
    core::Progress p("growing trees (levels)", static_cast<std::size_t>(job.settings.trees) * (job.settings.max_depth + 1));
    f = forest::train_hand_part_forest(set, job.settings, &s.report, &p);
  }
  s.train_seconds = seconds_since(t0);
  s.training_data = data.identity();
  s.training_data["content_fingerprint_fnv1a"] = fmt::format("{:016x}", set.content_fingerprint);
  s.training_data["sampled_pixels"] = set.sample_count();
  f.training_data = s.training_data;
  nlohmann::json config = job.settings.to_json();
  config["data"] = nlohmann::json::array();
  for (const auto& d : job.data) config["data"].push_back(d.string());
  config["config_file"] = job.config_file;
  f.provenance = core::Provenance{"hf-train rdf", core::tool_version(), core::git_revision(), job.settings.seed, config};
  forest::save_hand_part_forest(job.out, f);
  s.model_file_bytes = std::filesystem::file_size(job.out);
  s.levels = f.levels;
  for (const auto& t : f.trees) s.split_nodes.push_back(t.split_count()), s.leaves.push_back(t.leaf_count);
  return s;
}

nlohmann::json RdfTrainingSummary::to_json() const {
  nlohmann::json j;
  j["training_frames"] = report.images;
  j["training_pixels"] = report.samples;
  for (std::size_t c = 0; c < report.class_counts.size(); ++c)
    j["training_pixels_per_class"][std::string(datasets::part_name(static_cast<std::uint8_t>(c)))] = report.class_counts[c];
  j["training_set_bytes"] = report.training_set_bytes;
  j["peak_tree_working_bytes"] = report.peak_working_bytes;
  j["model_memory_bytes"] = report.model_bytes;
  j["model_file_bytes"] = model_file_bytes;
  j["read_and_sample_seconds"] = load_seconds;
  j["train_seconds"] = train_seconds;
  j["split_nodes_per_tree"] = split_nodes;
  j["leaves_per_tree"] = leaves;
  j["training_data"] = training_data;
  for (std::size_t t = 0; t < levels.size(); ++t)
    for (const auto& l : levels[t])
      j["per_depth"].push_back({{"tree", t}, {"depth", l.depth}, {"nodes", l.nodes}, {"splits", l.splits},
                                {"leaves", l.leaves}, {"samples", l.samples}, {"mean_entropy_bits", l.mean_impurity},
                                {"mean_gain_bits", l.mean_gain}});
  return j;
}

std::string RdfTrainingSummary::table() const {
  std::string o;
  o += fmt::format("training: {} frames, {} pixels, {:.1f} s reading + {:.1f} s growing\n", report.images, report.samples,
                   load_seconds, train_seconds);
  o += fmt::format("memory: training set {:.1f} MB, peak tree working set {:.1f} MB; model {:.2f} MB in memory, {:.2f} MB on disk\n",
                   report.training_set_bytes / 1e6, report.peak_working_bytes / 1e6, report.model_bytes / 1e6,
                   static_cast<double>(model_file_bytes) / 1e6);
  o += fmt::format("\n  {:<5} {:>6} {:>9} {:>8} {:>8} {:>10} {:>12} {:>10}\n", "tree", "depth", "nodes", "splits", "leaves",
                   "samples", "entropy bits", "gain bits");
  for (std::size_t t = 0; t < levels.size(); ++t)
    for (const auto& l : levels[t])
      o += fmt::format("  {:<5} {:>6} {:>9} {:>8} {:>8} {:>10} {:>12.4f} {:>10.4f}\n", t, l.depth, l.nodes, l.splits, l.leaves,
                       l.samples, l.mean_impurity, l.mean_gain);
  return o;
}

}  // namespace hf::train
