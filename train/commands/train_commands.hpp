#pragma once
// The hf-train subcommands, one file each (train/commands/<family>_command.cpp). Each adds itself to
// the app: its flags, every one with its checked range, and a callback that runs it after parsing.
// A callback throws hf::core::Error (or any std::exception) for a failure; hf_train_main prints it
// as one line and exits 1. A new model family adds one declaration here and one line in main.
namespace CLI {
class App;
}

namespace hf::train {

void add_rdf_command(CLI::App& app);    // the per-pixel hand-part forest
void add_svm_command(CLI::App& app);    // the AR-glasses blob classifier
void add_bench_command(CLI::App& app);  // our forest against its peers on the same pixels
void add_ltm_command(CLI::App& app);    // the latent tree model of the hand (LRF §4.1)
void add_cdo_command(CLI::App& app);    // the CDO model-fitting tracker file
void add_rer_command(CLI::App& app);    // the residual error regressor of a CDO tracker
void add_rer_compact_command(CLI::App& app);  // an RER model file rewritten with folded tiers
void add_info_command(CLI::App& app);   // what a model file of any family holds
void add_holistic_command(CLI::App& app);  // the holistic joint-offset regression forest
void add_patch_command(CLI::App& app);     // the patch-based joint-offset regression forest
void add_retrieval_command(CLI::App& app); // the databases of hierarchical nearest-neighbour retrieval
void add_hso_command(CLI::App& app);       // HSO: partial-pose forests, silver and golden energies
void add_lrf_command(CLI::App& app);       // the Latent Regression Forest (LRF §4.2)

}  // namespace hf::train
