// hf-train svm: the AR-glasses false-positive rejection SVR from CVAR folders and synthetic scenes.
#include "datasets/core/atomic_write.hpp"
#include "datasets/core/cli_checks.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/setting_limits.hpp"
#include "train/commands/train_commands.hpp"
#include "train/svm_training.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <memory>

namespace hf::train {

namespace {

struct SvmFlags {
  SvmTrainingJob job;
  std::string settings, json_path, cvar;
};

void run(SvmFlags& f) {
  core::check_outputs_distinct({{"--root", f.cvar}, {"--settings", f.settings}},
                               {.files = {{"--out", f.job.out}, {"--json", f.json_path}}});
  if (!f.job.folders.empty() && f.cvar.empty()) throw core::Error("--folders needs --root");
  f.job.cvar_root = f.cvar;
  if (!f.settings.empty()) f.job.settings = fingertip::EstimatorSettings::from_toml_file(f.settings);
  f.job.extra_config = {{"settings_file", f.settings}};
  const SvmTrainingSummary s = run_svm_training(f.job);
  fmt::print("{}wrote {}\n", s.table(), f.job.out.string());
  if (!f.json_path.empty()) core::write_file_atomically(f.json_path, s.to_json().dump(2) + "\n");
}

}  // namespace

void add_svm_command(CLI::App& app) {
  namespace cli = core::cli;
  auto f = std::make_shared<SvmFlags>();
  CLI::App* svm = app.add_subcommand("svm", "the AR-glasses false-positive rejection SVR (EPS_SVR, RBF) on 48 contour distances");
  svm->add_option("--root", f->cvar, "CVAR root holding P1, P3, ... (annotated hand blobs)");
  svm->add_option("--folders", f->job.folders, "CVAR folders to train on (tune on P1 P3; P4 P5 are held out)");
  svm->add_option("--settings", f->settings, "estimator settings TOML ([planes], [blobs], [classifier], ...)");
  svm->add_option("--synthetic-hands", f->job.synthetic_hands, "synthetic hand scenes (positives, default 300)")
      ->check(cli::in_range(std::size_t{0}, core::kMaxFrames));
  svm->add_option("--synthetic-distractors", f->job.synthetic_distractors, "synthetic non-hand scenes (negatives, default 300)")
      ->check(cli::in_range(std::size_t{0}, core::kMaxFrames));
  svm->add_option("--held-object-scenes", f->job.held_object_scenes,
                  "synthetic held-object scenes: cylinders, boxes, a second hand, a bare forearm on the bottom edge, half "
                  "with the user's hand beside them (default 400)")
      ->check(cli::in_range(std::size_t{0}, core::kMaxFrames));
  svm->add_flag("!--no-mining", f->job.mine_all_blobs, "take only the blobs the estimator keeps from the CVAR folders, not every bottom-edge cluster");
  svm->add_flag("!--no-balance", f->job.balance, "do not repeat the smaller class to the larger's count");
  svm->add_flag("!--no-cross-validation", f->job.cross_validate, "skip the leave-one-folder-out scores");
  // The SVR's own domain: C and gamma positive, the tube no wider than the 0..1 targets.
  svm->add_option("--svr-c", f->job.svr.c, "SVR cost C")->check(cli::in_range(0.0, 1e6, true));
  svm->add_option("--svr-gamma", f->job.svr.gamma, "RBF gamma (features in decimetres)")->check(cli::in_range(0.0, 1e6, true));
  svm->add_option("--svr-epsilon", f->job.svr.epsilon, "SVR epsilon")->check(cli::in_range(0.0, 1.0));
  svm->add_option("--seed", f->job.seed, "seed of the synthetic scenes (default 1)")->check(cli::in_range(std::uint64_t{0}, core::kMaxSeed));
  svm->add_option("--out", f->job.out, "model file to write (HDF5)")->required();
  svm->add_option("--json", f->json_path, "also write the figures as JSON to this file");
  svm->callback([f] { run(*f); });
}

}  // namespace hf::train
