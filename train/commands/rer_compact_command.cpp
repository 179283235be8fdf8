// hf-train rer-compact: an RER model file of either format version rewritten as version 2, the
// folded tiers only (models/rer/rer_model_file.hpp): the same predictions, bit for bit.
#include "datasets/core/output_paths.hpp"
#include "models/rer/rer_model_file.hpp"
#include "train/commands/train_commands.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <memory>

namespace hf::train {

void add_rer_compact_command(CLI::App& app) {
  auto in = std::make_shared<std::string>(), out = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("rer-compact", "rewrite an RER model file with its tiers folded (format version 2; the same predictions)");
  c->add_option("--model", *in, "RER model file (hf-train rer, format version 1 or 2)")->required();
  c->add_option("--out", *out, "the compact model file to write (HDF5)")->required();
  c->callback([in, out] {
    core::check_outputs_distinct({{"--model", *in}}, {.files = {{"--out", *out}}});
    rer::RerModel m = rer::load_rer_model(*in);
    m.training_report["compacted_from"] = *in;
    rer::save_rer_model(*out, m, rer::RerStorage::kFolded);
    fmt::print("wrote {} ({} bytes; {} had {})\n", *out, std::filesystem::file_size(*out), *in, std::filesystem::file_size(*in));
  });
}

}  // namespace hf::train
