// hf-train rer: the Residual Error Regressor of a CDO tracker (guided-optimisation paper §6), trained
// by perturbing the tracker's initial state on the packs' frames and running it to convergence.
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/output_paths.hpp"
#include "train/commands/train_commands.hpp"
#include "train/rer_training.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <memory>

namespace hf::train {

namespace {

struct RerFlags {
  RerTrainingJob job;
  std::string config, json_path;
};

void run(RerFlags& f) {
  std::vector<core::PathFlag> inputs = {{"--config", f.config}, {"--tracker", f.job.tracker_model.string()}};
  for (const auto& d : f.job.data) inputs.push_back({"--data", d.string()});
  core::check_outputs_distinct(inputs, {.files = {{"--out", f.job.out}, {"--json", f.json_path}}});
  f.job.settings = f.config.empty() ? rer::RerSettings{} : rer::RerSettings::from_toml_file(f.config);
  f.job.config_file = f.config;
  const RerTrainingSummary s = run_rer_training(f.job);
  fmt::print("{}", s.table());
  fmt::print("wrote {}\n", f.job.out.string());
  if (!f.json_path.empty()) core::write_file_atomically(f.json_path, s.report.dump(2) + "\n");
}

}  // namespace

void add_rer_command(CLI::App& app) {
  auto f = std::make_shared<RerFlags>();
  CLI::App* c = app.add_subcommand("rer", "the residual error regressor of a CDO tracker (Krejov et al. 2017, section 6)");
  c->add_option("--tracker", f->job.tracker_model, "the CDO tracker file (hf-train cdo) whose estimates it corrects")->required();
  c->add_option("--data", f->job.data, "training pack(s) with ground-truth joints (repeatable)")->required();
  c->add_option("--config", f->config, "TOML settings (see train/configs/rer_default.toml)");
  c->add_option("--out", f->job.out, "RER model file to write (HDF5)")->required();
  c->add_option("--json", f->json_path, "also write the training figures as JSON to this file");
  c->add_flag("--keep-pca-basis", f->job.keep_pca_basis,
              "write format version 1 (each tier's PCA basis and ridge map, ~20x larger) instead of the folded tiers (the same predictions)");
  c->callback([f] { run(*f); });
}

}  // namespace hf::train
