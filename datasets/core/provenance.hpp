#pragma once
// What every output file records about how it was made: the tool, its version and git revision,
// the seed and the effective configuration. No wall-clock time is stored, so that the same seed
// and configuration give the same bytes.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::core {

const char* tool_version();   // handforge's version (CMake project version)
const char* git_revision();   // short git hash of the source tree at build time, "-dirty" if modified

struct Provenance {
  std::string tool;             // the executable or library entry point, e.g. "hf-label synth"
  std::string version = tool_version();
  std::string git_revision = hf::core::git_revision();
  std::uint64_t seed = 0;
  nlohmann::json config = nlohmann::json::object();  // effective configuration, after flags

  nlohmann::json to_json() const;
  static Provenance from_json(const nlohmann::json& j);
};

}  // namespace hf::core
