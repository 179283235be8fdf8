#include "eval/predict/prediction_run.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "datasets/core/progress.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/hand_parts.hpp"
#include "datasets/community_format.hpp"
#include "datasets/ground_truth.hpp"
#include "eval/prediction_file.hpp"
#include "models/segmentation/hand_region.hpp"

#include <chrono>
#include <exception>
#include <fmt/format.h>
#include <limits>
#include <mutex>
#include <optional>

namespace hf::predict {

namespace {

// What the driver keeps of one frame's prediction.
struct FrameResult {
  std::string id, sequence;
  datasets::JointPositions joints;  // in the data's layout
  std::map<std::string, std::uint64_t> figures;
  std::uint64_t classified_pixels = 0;
  bool has_truth = false, filtered = false;
  std::optional<eval::ConfusionMatrix> confusion, before_filter;
  segmentation::RegionScore region;  // the family's hand pixels against the data's (scored frames)
  std::optional<datasets::PartLabelImage> labels;  // only when writing the label pack
  nlohmann::json record;
};

void check_part_labels(const FramePartLabels& p, const datasets::Frame& f, const std::string& method) {
  const std::size_t size = f.depth.size();
  if (p.image.width_px != f.depth.width() || p.image.labels.size() != size)
    throw core::Error(fmt::format("{}: frame {}: part labels of {} pixels for a {}x{} image", method, f.id,
                            p.image.labels.size(), f.depth.width(), f.depth.height()));
  for (const std::uint32_t px : p.pixel)
    if (px >= size) throw core::Error(fmt::format("{}: frame {}: classified pixel {} outside the image", method, f.id, px));
  if (p.before_filter && p.before_filter->size() != p.pixel.size())
    throw core::Error(fmt::format("{}: frame {}: {} labels before the filter for {} classified pixels", method, f.id,
                            p.before_filter->size(), p.pixel.size()));
}

// Tallies the frame's labels against the data's (Eq. (5)'s argmax per classified pixel, and the
// labels before the family's filter when it ran one).
void score(const FramePartLabels& p, const datasets::PartLabelImage& truth, int classes, FrameResult& r) {
  r.has_truth = true;
  // The segmentation on its own: every pixel the family took for hand (classified, or left out of a
  // subset) against the data's hand pixels (labelled parts and hand pixels left unlabelled).
  std::vector<std::uint8_t> kept(truth.labels.size()), hand(truth.labels.size());
  for (std::size_t px = 0; px < truth.labels.size(); ++px) {
    kept[px] = p.image.labels[px] != datasets::kBackgroundLabel;
    hand[px] = truth.labels[px] != datasets::kBackgroundLabel;
  }
  r.region = segmentation::score_region(kept, hand);
  r.confusion.emplace(classes);
  for (const std::uint32_t px : p.pixel) r.confusion->add(truth.labels[px], p.image.labels[px]);
  if (!p.before_filter) return;
  r.before_filter.emplace(classes);
  for (std::size_t k = 0; k < p.pixel.size(); ++k) r.before_filter->add(truth.labels[p.pixel[k]], (*p.before_filter)[k]);
}

}  // namespace

PredictionSummary run_prediction(Predictor& predictor, const PredictionInput& input, const PredictionOutputs& outputs) {
  // Order: check the request, predict every frame (in order on one thread for a stateful predictor,
  // in parallel otherwise, each frame into its own slot), total the figures and scores in frame
  // order, then write the predictions, the text, the label pack, and let the predictor finish.
  if (outputs.predictions.empty()) throw core::Error("hf-predict needs --out");
  if (outputs.text.empty() && !(outputs.text_joint_set.empty() && outputs.text_frame_names.empty()))
    throw core::Error("--text-joint-set and --text-frame-names describe the --text file: give --text too");
  if (!outputs.text_joint_set.empty()) datasets::benchmark_joints(outputs.text_joint_set);  // an unknown name fails here
  const int classes = predictor.part_class_count();
  if (!outputs.labels.empty() && classes == 0)
    throw core::Error(fmt::format("--labels: {} gives no per-pixel part labels", predictor.method()));
  const auto t0 = std::chrono::steady_clock::now();
  const datasets::FrameSource& data = *input.source;
  const datasets::JointLayout& layout = data.layout();
  const datasets::JointLayout& predicted = predictor.joint_layout(layout);
  const std::optional<datasets::JointMapping> to_layout =
      predicted.name() == layout.name() ? std::nullopt : std::optional(datasets::map_between(predicted.name(), layout.name()));
  const int J = layout.size();
  const std::size_t n = data.size();
  const std::string method = predictor.method();
  const bool keep_labels = !outputs.labels.empty();

  std::vector<FrameResult> results(n);
  const auto predict_frame = [&](const datasets::Frame& f, std::size_t i) {
    FramePrediction p = predictor.predict(f, i);
    if (p.joints.size() != predicted.size())
      throw core::Error(fmt::format("{}: frame {}: {} joints where layout '{}' has {}", method, f.id, p.joints.size(),
                              predicted.name(), predicted.size()));
    FrameResult& r = results[i];
    r.id = f.id, r.sequence = f.sequence;
    r.joints = to_layout ? to_layout->apply(p.joints) : std::move(p.joints);
    r.figures = std::move(p.figures);
    r.record = std::move(p.record);
    if (p.parts) {
      check_part_labels(*p.parts, f, method);
      r.classified_pixels = p.parts->pixel.size();
      r.filtered = p.parts->before_filter.has_value();
      if (f.parts) score(*p.parts, *f.parts, classes, r);
      if (keep_labels) r.labels = std::move(p.parts->image);
    } else if (classes > 0) {
      throw core::Error(fmt::format("{}: frame {}: no part labels", method, f.id));
    }
  };
  {
    core::Progress progress(fmt::format("predicting ({})", method), n);
    if (predictor.stateful()) {
      for (std::size_t i = 0; i < n; ++i) {
        const datasets::Frame f = data.load(i);
        if (i == 0 || f.sequence != results[i - 1].sequence) predictor.begin_sequence(f.sequence);
        predict_frame(f, i);
        progress.tick();
      }
    } else {
      core::ParallelFailures failures;
#pragma omp parallel for schedule(dynamic)
      for (std::size_t i = 0; i < n; ++i) {
        failures.run(i, [&] { predict_frame(data.load(i), i); });
        progress.tick();
      }
      failures.rethrow();
    }
    progress.finish();
  }

  PredictionSummary s;
  s.method = method;
  s.joint_layout = layout.name();
  s.frames = n;
  s.part_classes = classes;
  s.confusion = eval::ConfusionMatrix(classes);
  s.before_filter = eval::ConfusionMatrix(classes);
  for (const FrameResult& r : results) {
    for (const auto& [name, value] : r.figures) s.figures[name] += value;
    s.classified_pixels += r.classified_pixels;
    s.scored = s.scored || r.has_truth;
    s.filtered = s.filtered || r.filtered;
    if (r.confusion) s.confusion.merge(*r.confusion), s.segmentation.merge(r.region);
    if (r.before_filter) s.before_filter.merge(*r.before_filter);
  }

  nlohmann::json config = predictor.config();
  config[input.identity_key] = input.identity;
  s.config = config;
  const core::Provenance prov{"hf-predict", core::tool_version(), core::git_revision(), predictor.seed(), std::move(config)};

  eval::PredictionFile pred;
  pred.method = method;
  pred.camera = data.camera();
  pred.provenance = prov;
  pred.poses.joint_set = layout.name();
  pred.poses.fingertips_unordered = predictor.fingertips_unordered();
  pred.poses.resize(n, J);
  for (std::size_t i = 0; i < n; ++i) {
    const datasets::JointPositions& q = results[i].joints;
    pred.poses.frame_ids[i] = results[i].id;
    pred.poses.sequences[i] = results[i].sequence;
    for (int j = 0; j < J; ++j) {
      const bool ok = q.valid[j];
      pred.poses.valid[i * J + j] = ok;
      for (int a = 0; a < 3; ++a) pred.poses.xyz_mm[(i * J + j) * 3 + a] = ok ? q.xyz_mm(a, j) : 0.0;
    }
  }
  eval::write_predictions(outputs.predictions, pred);

  if (!outputs.text.empty()) {
    const datasets::PoseSet text_poses =
        outputs.text_joint_set.empty() ? pred.poses : datasets::to_joint_set(pred.poses, outputs.text_joint_set);
    const int TJ = text_poses.joint_count;
    datasets::UvdTable t;
    t.joint_count = TJ;
    t.frame_names.assign(n, "");  // bare numbers: the names go to their own file
    t.uvd.assign(n * 3 * TJ, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < TJ; ++j)
        if (text_poses.is_valid(i, j)) {
          const Eigen::Vector3d uvd = pred.camera.xyz_to_uvd(Eigen::Vector3d(text_poses.joint(i, j)));
          for (int a = 0; a < 3; ++a) t.uvd[(i * TJ + j) * 3 + a] = uvd(a);
        }
    datasets::write_uvd_file(outputs.text, t);
  }
  if (!outputs.text_frame_names.empty()) {
    std::string names;
    for (const std::string& id : pred.poses.frame_ids) names += id + "\n";
    core::write_file_atomically(outputs.text_frame_names, names);
  }
  if (keep_labels) {
    datasets::DatasetPackWriter w(outputs.labels, datasets::PackHeader{data.camera(), layout.name(), {}, true, prov});
    for (std::size_t i = 0; i < n; ++i) {
      datasets::Frame f = data.load(i);
      f.parts = std::move(results[i].labels);
      f.joints = std::move(results[i].joints);
      w.append(f);
    }
    w.commit();
  }
  std::vector<nlohmann::json> records(n);
  for (std::size_t i = 0; i < n; ++i) records[i] = std::move(results[i].record);
  predictor.finish(records, prov);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace hf::predict
