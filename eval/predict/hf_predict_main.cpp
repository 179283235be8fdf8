// hf-predict: run a model over a dataset and write the predictions hf-eval reads.
//   --model FILE: the model file's kind picks the predictor (predictor_registry.hpp): a hand-part
//     forest (hf-train rdf) labels pixels and proposes joints by per-part mean shift; a blob
//     classifier (hf-train svm) runs the AR-glasses estimator with it.
//   --method NAME: a family that runs without a model file (fingertips: the AR-glasses estimator).
//   --data PACK... or --root DIR [--dataset NAME]: the frames (prediction_input.hpp).
//   bench: single-thread frames per second of the AR-glasses estimator in the paper's three
//     configurations (Table 2).
//   bench-cdo: the CDO tracker against the forest's mean-shift joints (error; speed per stage).
//   bench-rer: CDO + the residual error regressor against CDO alone (error per tier; speed per tier).
//   bench-retrieval: the hierarchical search's stages (error; queries per second, one thread).
#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/atomic_write.hpp"

#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/setting_limits.hpp"
#include "datasets/core/tool_cli.hpp"
#include "datasets/core/tool_init.hpp"
#include "eval/predict/bench/cdo_bench.hpp"
#include "eval/predict/bench/fingertip_speed_bench.hpp"
#include "eval/predict/bench/rer_bench.hpp"
#include "eval/predict/bench/retrieval_bench.hpp"
#include "eval/predict/prediction_run.hpp"
#include "eval/predict/predictor_registry.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <optional>

namespace {

// One family's factory and the option group its flags went into.
struct FamilyFlags {
  const hf::predict::PredictorFamily* family;
  std::unique_ptr<hf::predict::PredictorFactory> factory;
  CLI::App* group;
};

// The chosen family's factory. Flags of another family would be silently ignored: refuses them.
const hf::predict::PredictorFactory& factory_of(const std::vector<FamilyFlags>& all, const hf::predict::PredictorFamily& chosen) {
  const hf::predict::PredictorFactory* factory = nullptr;
  for (const FamilyFlags& f : all) {
    if (f.family == &chosen) {
      factory = f.factory.get();
      continue;
    }
    for (const CLI::Option* o : f.group->get_options())
      if (o->count() > 0)
        throw hf::core::Error(fmt::format("{} is a flag of the {}; this run is the {}", o->get_name(), f.family->title, chosen.title));
  }
  return *factory;
}

}  // namespace

int main(int argc, char** argv) {
  hf::core::init_tool();
  // Order: every family adds its flags, the command line is parsed, the model file's kind (or
  // --method) picks the family, its predictor is made, the frames are opened, the driver runs.
  CLI::App app{"hf-predict: run a model over a dataset (--model FILE: the file's kind picks the predictor; --method "
               "fingertips: the AR-glasses estimator without a model file) and write HDF5 predictions for hf-eval"};
  std::filesystem::path model, json_path;
  std::string method;
  std::vector<std::filesystem::path> packs;
  std::string dataset = "cvar";
  std::filesystem::path root;
  std::vector<std::string> folders;
  hf::predict::PredictionOutputs outputs;
  app.require_subcommand(0, 1);
  hf::core::cli::add_common_flags(app, {.threads = true});
  app.add_option("--model", model, "model file from hf-train; its kind picks the predictor")->check(CLI::ExistingFile);
  app.add_option("--method", method, "run a family without a model file: fingertips (the AR-glasses estimator)")
      ->check(CLI::IsMember(hf::predict::untrained_methods()));
  app.add_option("--data", packs, "dataset pack(s) to predict, read in order (repeatable)")->check(CLI::ExistingFile);
  CLI::Option* dataset_option = app.add_option("--dataset", dataset, "with --root: the dataset's loader (default cvar)")
                                    ->check(CLI::IsMember(hf::datasets::dataset_names()));
  app.add_option("--root", root, "dataset root read by its loader (or the pack file with --dataset pack)")->check(CLI::ExistingPath);
  app.add_option("--folders", folders, "with --root: sequences/folders to read (e.g. P1 P3; default all)");
  app.add_option("--out", outputs.predictions, "HDF5 predictions for hf-eval (joints in the data's joint layout)");
  app.add_option("--text", outputs.text,
                 "also write the joints as community-format text: one frame per line, bare numbers, J x (u v d)");
  app.add_option("--text-joint-set", outputs.text_joint_set,
                 "joint set of the --text file (default: the data's), e.g. icvl for a canonical synthetic pack")
      ->check(CLI::IsMember(hf::datasets::benchmark_joint_set_names()));
  app.add_option("--text-frame-names", outputs.text_frame_names, "also write the --text file's frame names, one per line");
  app.add_option("--labels", outputs.labels,
                 "families that label pixels: also write the labels as a dataset pack (depth, predicted parts, joints)");
  app.add_option("--json", json_path, "also write the figures as JSON to this file");

  std::vector<FamilyFlags> families;
  for (const hf::predict::PredictorFamily& family : hf::predict::predictor_families()) {
    families.push_back({&family, family.make_factory(), app.add_option_group(family.title)});
    families.back().factory->add_flags(*families.back().group);
  }

  CLI::App* bench = app.add_subcommand("bench", "single-thread frames per second of the AR-glasses estimator in the paper's three configurations");
  std::string bench_settings, bench_model, bench_json;
  std::size_t bench_frames = 100;
  int bench_repeats = 3;
  std::uint64_t bench_seed = 1;
  bench->add_option("--settings", bench_settings, "estimator settings TOML (default: the built-in defaults)");
  bench->add_option("--svm-model", bench_model, "blob classifier from hf-train svm (default: none)");
  bench->add_option("--frames", bench_frames, "synthetic scenes per configuration")
      ->check(hf::core::cli::in_range(std::size_t{1}, std::size_t{100000}));
  bench->add_option("--repeats", bench_repeats, "passes over the scenes")->check(hf::core::cli::in_range(1, 1000));
  bench->add_option("--seed", bench_seed, "seed of the synthetic scenes")->check(hf::core::cli::in_range(std::uint64_t{0}, hf::core::kMaxSeed));
  bench->add_option("--json", bench_json, "also write the figures as JSON to this file");
  CLI::App* bench_cdo = app.add_subcommand(
      "bench-cdo", "the CDO tracker against the forest's mean-shift joints on the same frames: error, and speed per stage, single thread");
  std::string cdo_model, cdo_json;
  std::vector<std::string> cdo_packs;
  std::size_t cdo_frames = 1000;
  bench_cdo->add_option("--model", cdo_model, "tracker file from hf-train cdo")->required();
  bench_cdo->add_option("--data", cdo_packs, "pack(s) with ground truth, frames in sequence order")->required();
  bench_cdo->add_option("--frames", cdo_frames, "at most this many frames")->check(hf::core::cli::in_range(std::size_t{1}, std::size_t{10000000}));
  bool cdo_independent = false, cdo_pack_labels = false;
  bench_cdo->add_flag("--pack-labels", cdo_pack_labels, "fit CDO to the pack's own part labels instead of the forest's (diagnostic)");
  bool cdo_true_pose = false;
  bench_cdo->add_flag("--true-pose-check", cdo_true_pose, "also check the body model at the pack's true poses (one pack with /pose; diagnostic)");
  bench_cdo->add_flag("--independent-frames", cdo_independent, "reset the tracker before every frame (packs of unrelated poses)");
  bench_cdo->add_option("--json", cdo_json, "also write the figures as JSON to this file");
  CLI::App* bench_rer =
      app.add_subcommand("bench-rer", "CDO + the residual error regressor against CDO alone on the same frames: error per tier, speed, single thread");
  std::string rer_model, rer_json;
  std::vector<std::string> rer_packs;
  std::size_t rer_frames = 1000;
  bool rer_independent = false;
  bench_rer->add_option("--model", rer_model, "RER model file from hf-train rer (names its tracker)")->required();
  bench_rer->add_option("--data", rer_packs, "pack(s) with ground truth, frames in sequence order")->required();
  bench_rer->add_option("--frames", rer_frames, "at most this many frames")->check(hf::core::cli::in_range(std::size_t{1}, std::size_t{10000000}));
  bench_rer->add_flag("--independent-frames", rer_independent, "reset the tracker before every frame (packs of unrelated poses)");
  bench_rer->add_option("--json", rer_json, "also write the figures as JSON to this file");
  CLI::App* bench_retrieval = app.add_subcommand(
      "bench-retrieval", "the hierarchical retrieval's stages on the same frames: error, queries per second on one thread, speed over the stage before");
  std::string retrieval_model, retrieval_json;
  std::vector<std::string> retrieval_packs;
  std::size_t retrieval_frames = 1000;
  bench_retrieval->add_option("--model", retrieval_model, "database file from hf-train retrieval")->required();
  bench_retrieval->add_option("--data", retrieval_packs, "pack(s) with ground truth, frames in sequence order")->required();
  bench_retrieval->add_option("--frames", retrieval_frames, "at most this many frames")
      ->check(hf::core::cli::in_range(std::size_t{1}, std::size_t{10000000}));
  bench_retrieval->add_option("--json", retrieval_json, "also write the figures as JSON to this file");
  if (const std::optional<int> code = hf::core::cli::parse_tool(app, argc, argv)) return *code;
  try {
    if (bench_retrieval->parsed()) {
      std::vector<hf::core::PathFlag> inputs = {{"--model", retrieval_model}};
      std::vector<std::filesystem::path> paths;
      for (const auto& p : retrieval_packs) inputs.push_back({"--data", p}), paths.push_back(p);
      hf::core::check_outputs_distinct(inputs, {.files = {{"--json", retrieval_json}}});
      const nlohmann::json j = hf::predict::run_retrieval_bench_report(retrieval_model, paths, retrieval_frames, hf::retrieval::SearchSettings{});
      if (!retrieval_json.empty()) hf::core::write_file_atomically(retrieval_json, j.dump(2) + "\n");
      return hf::core::cli::kExitSuccess;
    }
    if (bench_rer->parsed()) {
      std::vector<hf::core::PathFlag> inputs = {{"--model", rer_model}};
      std::vector<std::filesystem::path> paths;
      for (const auto& p : rer_packs) inputs.push_back({"--data", p}), paths.push_back(p);
      hf::core::check_outputs_distinct(inputs, {.files = {{"--json", rer_json}}});
      const nlohmann::json j = hf::predict::run_rer_bench_report(rer_model, paths, rer_frames, rer_independent);
      if (!rer_json.empty()) hf::core::write_file_atomically(rer_json, j.dump(2) + "\n");
      return hf::core::cli::kExitSuccess;
    }
    if (bench_cdo->parsed()) {
      std::vector<hf::core::PathFlag> inputs = {{"--model", cdo_model}};
      std::vector<std::filesystem::path> paths;
      for (const auto& p : cdo_packs) inputs.push_back({"--data", p}), paths.push_back(p);
      hf::core::check_outputs_distinct(inputs, {.files = {{"--json", cdo_json}}});
      const nlohmann::json j = hf::predict::run_cdo_bench_report(cdo_model, paths, cdo_frames, cdo_independent, cdo_pack_labels, cdo_true_pose);
      if (!cdo_json.empty()) hf::core::write_file_atomically(cdo_json, j.dump(2) + "\n");
      return hf::core::cli::kExitSuccess;
    }
    if (bench->parsed()) {
      hf::core::check_outputs_distinct({{"--settings", bench_settings}, {"--svm-model", bench_model}},
                                       {.files = {{"--json", bench_json}}});
      std::optional<hf::fingertip::BlobClassifier> clf;
      if (!bench_model.empty()) clf = hf::fingertip::BlobClassifier::load(bench_model);
      const hf::fingertip::HandModelEstimator est(
          bench_settings.empty() ? hf::fingertip::EstimatorSettings{} : hf::fingertip::EstimatorSettings::from_toml_file(bench_settings),
          std::move(clf));
      const nlohmann::json config{{"settings", est.settings().to_json()}, {"settings_file", bench_settings},
                                  {"svm_model", bench_model}, {"frames", bench_frames}, {"repeats", bench_repeats}};
      const nlohmann::json j = hf::predict::run_speed_benchmark_report(est, bench_frames, bench_repeats, bench_seed, config);
      if (!bench_json.empty()) hf::core::write_file_atomically(bench_json, j.dump(2) + "\n");
      return 0;
    }
    if (outputs.predictions.empty()) throw hf::core::Error("--out is required");
    std::vector<hf::core::PathFlag> inputs = {{"--model", model}, {"--root", root}};
    for (const auto& p : packs) inputs.push_back({"--data", p});
    hf::core::check_outputs_distinct(inputs, {.files = {{"--out", outputs.predictions}, {"--text", outputs.text},
                                                        {"--labels", outputs.labels}, {"--json", json_path},
                                                        {"--text-frame-names", outputs.text_frame_names}}});
    if (model.empty() == method.empty())
      throw hf::core::Error(fmt::format("give either --model FILE (a trained model) or --method NAME (runs untrained; known: {})",
                                  fmt::join(hf::predict::untrained_methods(), ", ")));
    if (packs.empty() == root.empty()) throw hf::core::Error("give the frames as --data PACK... or as --root DIR [--dataset NAME]");
    if (!packs.empty() && (dataset_option->count() > 0 || !folders.empty()))
      throw hf::core::Error("--dataset and --folders go with --root, not with --data");
    const hf::predict::PredictorFamily& family =
        model.empty() ? hf::predict::predictor_family_for_method(method) : hf::predict::predictor_family_for_model(model);
    const std::unique_ptr<hf::predict::Predictor> predictor = factory_of(families, family).create(model);
    hf::datasets::DatasetOptions options;
    options.sequences = folders;
    const hf::predict::PredictionInput input =
        packs.empty() ? hf::predict::open_dataset_input(dataset, root, options) : hf::predict::open_pack_input(packs);
    const hf::predict::PredictionSummary s = hf::predict::run_prediction(*predictor, input, outputs);
    fmt::print("{}", s.table());
    fmt::print("wrote {}\n", outputs.predictions.string());
    if (!json_path.empty()) hf::core::write_file_atomically(json_path, s.to_json().dump(2) + "\n");
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hf-predict: error: {}\n", e.what());
    return 1;
  }
}
