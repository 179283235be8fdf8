#pragma once
// The configurations shipped in train/configs/, compiled into hf-train at build time (CMake reads the
// files; train/shipped_configs.cpp.in), so that a subcommand run without --config uses exactly the
// file the README and the demo quote: one source for the defaults, which a user can also read and copy.
#include <string_view>

namespace hf::train {

// The text of train/configs/rdf_default.toml as it was when hf-train was built.
std::string_view shipped_rdf_default_toml();
// How errors and the model's provenance name it.
inline constexpr const char* kShippedRdfDefaultName = "train/configs/rdf_default.toml (built into hf-train)";

}  // namespace hf::train
