// hf-predict: run a trained hand-part forest over dataset packs: per-pixel labels, per-part
// mean-shift joints, HDF5 predictions for hf-eval and community-format text.
#include "datasets/atomic_write.hpp"
#include "datasets/error.hpp"
#include "eval/rdf_prediction_run.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <optional>

int main(int argc, char** argv) {
  CLI::App app{"hf-predict: label the hand pixels of dataset packs with a trained hand-part forest and propose joints"};
  hf::eval::RdfPredictionJob job;
  std::string json_path;
  std::optional<double> radius;
  app.add_option("--model", job.model, "model file from hf-train rdf")->required();
  app.add_option("--data", job.data, "dataset pack(s) to label (repeatable)")->required();
  app.add_option("--out", job.out, "HDF5 predictions for hf-eval (joints in the data's joint layout)")->required();
  app.add_option("--text", job.text_out, "also write the joints as community-format text (J x u v d per line)");
  app.add_option("--labels", job.labels_out, "also write the per-pixel labels as a dataset pack (depth, predicted parts, joints)");
  app.add_option("--max-pixels", job.labelling.max_pixels, "classify a random subset of this many hand pixels per frame (0 = all)");
  app.add_option("--seed", job.labelling.seed, "seed of the pixel subset");
  app.add_option("--segment-radius-mm", radius, "hand = valid pixels within this radius of the joints' centre (default: the model's)");
  app.add_option("--bandwidth-mm", job.mean_shift.bandwidth_mm, "mean-shift kernel bandwidth (default 20)");
  app.add_option("--min-probability", job.mean_shift.min_probability, "points below this part probability are left out (default 0.2)");
  app.add_option("--json", json_path, "also write the figures as JSON to this file");
  CLI11_PARSE(app, argc, argv);
  try {
    if (radius) job.segment_like_training = false, job.labelling.segmentation.radius_mm = *radius;
    if (job.mean_shift.bandwidth_mm <= 0) throw hf::Error("--bandwidth-mm must be > 0");
    if (job.labelling.max_pixels < 0) throw hf::Error("--max-pixels must be >= 0");
    const hf::eval::RdfPredictionSummary s = hf::eval::run_rdf_prediction(job);
    fmt::print("{}", s.table());
    fmt::print("wrote {}\n", job.out.string());
    if (!json_path.empty()) hf::write_file_atomically(json_path, s.to_json().dump(2) + "\n");
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hf-predict: error: {}\n", e.what());
    return 1;
  }
}
