// hf-train: grow a model, one subcommand per model family (train/commands/<family>_command.cpp):
// rdf (the per-pixel hand-part forest, from dataset packs), svm (the AR-glasses blob classifier,
// from CVAR folders and synthetic scenes), bench (our forest against its peers on the same pixels),
// holistic and patch (the joint-offset regression forests, from dataset packs), ltm (the latent tree
// model of the hand's joints, from dataset packs), info (what a model file holds).
// Each subcommand runs from its parse callback; exit codes and flags common to every tool are in
// datasets/core/tool_cli.hpp.
#include "datasets/core/tool_cli.hpp"
#include "datasets/core/tool_init.hpp"
#include "train/commands/train_commands.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <optional>

int main(int argc, char** argv) {
  hf::core::init_tool();
  CLI::App app{"hf-train: grow a model, one subcommand per model family (rdf from dataset packs of hf-label synth or "
               "hf-data convert; svm from CVAR folders and synthetic scenes; ltm, the hand's latent tree model, from packs); bench "
               "compares our forest with its peers"};
  app.require_subcommand(1);
  hf::core::cli::add_common_flags(app, {.threads = true});
  hf::train::add_rdf_command(app);
  hf::train::add_svm_command(app);
  hf::train::add_bench_command(app);
  hf::train::add_ltm_command(app);
  hf::train::add_cdo_command(app);
  hf::train::add_rer_command(app);
  hf::train::add_rer_compact_command(app);
  hf::train::add_info_command(app);
  hf::train::add_holistic_command(app);
  hf::train::add_patch_command(app);
  hf::train::add_retrieval_command(app);
  hf::train::add_hso_command(app);
  hf::train::add_lrf_command(app);
  try {
    if (const std::optional<int> code = hf::core::cli::parse_tool(app, argc, argv)) return *code;
    return hf::core::cli::kExitSuccess;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hf-train: error: {}\n", e.what());
    return hf::core::cli::kExitFailure;
  }
}
