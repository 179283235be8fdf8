#include "eval/predict/rdf_prediction_run.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/community_format.hpp"
#include "datasets/core/progress.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/hand_parts.hpp"
#include "datasets/pack_list.hpp"
#include "eval/prediction_file.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <limits>
#include <mutex>
#include <optional>

namespace hf::eval {

RdfPredictionSummary run_rdf_prediction(const RdfPredictionJob& job) {
  const auto t0 = std::chrono::steady_clock::now();
  const forest::HandPartForest model = forest::load_hand_part_forest(job.model);
  const PackList data(job.data);
  forest::LabellingSettings labelling = job.labelling;
  if (job.segment_like_training) labelling.segmentation.radius_mm = model.settings.segment_radius_mm;
  labelling.filter = model.settings.posterior_filter();
  if (job.filter_radius_mm) labelling.filter.radius_mm = *job.filter_radius_mm;
  if (job.filter_depth_gate_mm) labelling.filter.depth_gate_mm = *job.filter_depth_gate_mm;
  const std::string layout = data.layout().name();
  const JointMapping to_layout = map_between("canonical", layout);
  const int J = data.layout().size();
  const std::size_t n = data.size();

  RdfPredictionSummary s;
  s.frames = n;
  s.joint_layout = layout;
  s.confusion = eval::ConfusionMatrix(model.class_count());
  s.forest_confusion = eval::ConfusionMatrix(model.class_count());
  s.filter = labelling.filter;
  std::vector<JointPositions> joints(n);
  std::vector<Frame> frames_for_pack;  // only when writing the label pack
  std::vector<eval::ConfusionMatrix> per_frame(n, eval::ConfusionMatrix(model.class_count()));
  std::vector<eval::ConfusionMatrix> per_frame_forest(n, eval::ConfusionMatrix(model.class_count()));
  std::vector<std::size_t> classified(n, 0);
  std::vector<std::string> ids(n), sequences(n);
  std::vector<std::optional<PartLabelImage>> labels(job.labels_out.empty() ? 0 : n);
  std::vector<std::uint8_t> has_truth(n, 0);
  std::exception_ptr failure;
  std::mutex failure_mutex;
  {
    Progress progress("labelling frames", n);
#pragma omp parallel for schedule(dynamic)
    for (std::size_t i = 0; i < n; ++i) {
      try {
        const Frame f = data.load(i);
        const forest::FrameLabelling l = forest::label_frame(model, f, labelling, i);
        classified[i] = l.pixel.size();
        if (f.parts) {
          has_truth[i] = 1;
          for (std::size_t k = 0; k < l.pixel.size(); ++k) {
            per_frame[i].add(f.parts->labels[l.pixel[k]], l.label[k]);
            if (labelling.filter.enabled()) per_frame_forest[i].add(f.parts->labels[l.pixel[k]], l.forest_label[k]);
          }
        }
        joints[i] = to_layout.apply(model.joints.apply(forest::part_modes(l, f, job.mean_shift)));
        ids[i] = f.id, sequences[i] = f.sequence;
        if (!labels.empty()) labels[i] = l.image;
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
      progress.tick();
    }
  }
  if (failure) std::rethrow_exception(failure);
  for (std::size_t i = 0; i < n; ++i) {
    s.confusion.merge(per_frame[i]);
    s.forest_confusion.merge(per_frame_forest[i]);
    s.classified_pixels += classified[i];
    s.scored = s.scored || has_truth[i];
  }

  nlohmann::json config = {{"model", job.model.string()},
                           {"segment_radius_mm", labelling.segmentation.radius_mm},
                           {"max_pixels", labelling.max_pixels},
                           {"posterior_filter",
                            {{"radius_mm", labelling.filter.radius_mm}, {"depth_gate_mm", labelling.filter.depth_gate_mm}}},
                           {"mean_shift",
                            {{"bandwidth_mm", job.mean_shift.bandwidth_mm},
                             {"min_probability", job.mean_shift.min_probability},
                             {"seeds", job.mean_shift.seeds},
                             {"max_iterations", job.mean_shift.max_iterations}}},
                           {"model_provenance", model.provenance.to_json()}};
  config["data"] = data.identity();
  const Provenance prov{"hf-predict", tool_version(), git_revision(), labelling.seed, config};

  eval::PredictionFile pred;
  pred.method = "hand-part-rdf";
  pred.camera = data.camera();
  pred.provenance = prov;
  pred.poses.joint_set = layout;
  pred.poses.resize(n, J);
  for (std::size_t i = 0; i < n; ++i) {
    pred.poses.frame_ids[i] = ids[i];
    pred.poses.sequences[i] = sequences[i];
    for (int j = 0; j < J; ++j) {
      const bool ok = joints[i].size() == J && joints[i].valid[j];
      pred.poses.valid[i * J + j] = ok;
      for (int a = 0; a < 3; ++a) pred.poses.xyz_mm[(i * J + j) * 3 + a] = ok ? joints[i].xyz_mm(a, j) : 0.0;
    }
  }
  eval::write_predictions(job.out, pred);

  if (!job.text_out.empty()) {
    UvdTable t;
    t.joint_count = J;
    t.frame_names = ids;
    t.uvd.assign(n * 3 * J, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < J; ++j)
        if (pred.poses.valid[i * J + j]) {
          const Eigen::Vector3d uvd = pred.camera.xyz_to_uvd(Eigen::Vector3d(joints[i].xyz_mm.col(j)));
          for (int a = 0; a < 3; ++a) t.uvd[(i * J + j) * 3 + a] = uvd(a);
        }
    write_uvd_file(job.text_out, t);
  }
  if (!job.labels_out.empty()) {
    DatasetPackWriter w(job.labels_out, PackHeader{data.camera(), layout, {}, true, prov});
    for (std::size_t i = 0; i < n; ++i) {
      Frame f = data.load(i);
      f.parts = std::move(labels[i]);
      f.joints = joints[i].size() == J ? joints[i] : JointPositions(J);
      w.append(f);
    }
    w.commit();
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

nlohmann::json RdfPredictionSummary::to_json() const {
  nlohmann::json j;
  j["frames"] = frames;
  j["classified_pixels"] = classified_pixels;
  j["joint_layout"] = joint_layout;
  j["seconds"] = seconds;
  j["scored_against_pack_labels"] = scored;
  j["posterior_filter"] = {{"radius_mm", filter.radius_mm}, {"depth_gate_mm", filter.depth_gate_mm}};
  if (scored) {
    j["per_pixel"] = confusion.to_json();
    if (filter.enabled()) j["per_pixel_before_filter"] = forest_confusion.to_json();
  }
  return j;
}

std::string RdfPredictionSummary::table() const {
  std::string o = fmt::format("labelled {} frames, {} pixels, in {:.1f} s; joints in layout '{}'\n", frames,
                              classified_pixels, seconds, joint_layout);
  if (!scored) return o + "no part labels in the data: per-pixel accuracy not scored\n";
  const bool f = filter.enabled();
  if (f)
    o += fmt::format("posterior filter: radius {:g} mm, depth gate {:g} mm (the 'Eq. 5' column is the forest's argmax before it)\n",
                     filter.radius_mm, filter.depth_gate_mm);
  o += fmt::format("\n  {:<12} {:>10} {:>10}{}\n", "part", "pixels", "accuracy", f ? fmt::format(" {:>10}", "Eq. 5") : "");
  auto row = [&](std::string_view name, const std::string& count, double a, double b) {
    o += fmt::format("  {:<12} {:>10} {:>9.1f}%{}\n", name, count, 100 * a, f ? fmt::format(" {:>9.1f}%", 100 * b) : "");
  };
  for (int c = 0; c < confusion.class_count(); ++c) {
    if (!confusion.truth_total(c)) continue;
    row(part_name(static_cast<std::uint8_t>(c)), std::to_string(confusion.truth_total(c)), confusion.class_accuracy(c),
        forest_confusion.class_accuracy(c));
  }
  row("mean (class)", "", confusion.mean_class_accuracy(), forest_confusion.mean_class_accuracy());
  row("all pixels", std::to_string(confusion.total()), confusion.pixel_accuracy(), forest_confusion.pixel_accuracy());
  o += "\n  confusion (rows: truth, columns: predicted, % of the row)\n  " + fmt::format("{:<10}", "");
  for (int p = 0; p < confusion.class_count(); ++p) o += fmt::format("{:>5}", p);
  o += "\n";
  for (int c = 0; c < confusion.class_count(); ++c) {
    const auto t = confusion.truth_total(c);
    if (!t) continue;
    o += fmt::format("  {:<10}", part_name(static_cast<std::uint8_t>(c)));
    for (int p = 0; p < confusion.class_count(); ++p)
      o += fmt::format("{:>5.0f}", 100.0 * static_cast<double>(confusion.count(c, p)) / static_cast<double>(t));
    o += "\n";
  }
  return o;
}

}  // namespace hf::eval
