#include "datasets/core/provenance.hpp"

namespace hf::core {

nlohmann::json Provenance::to_json() const {
  return {{"tool", tool}, {"version", version}, {"git_revision", git_revision}, {"seed", seed}, {"config", config}};
}

Provenance Provenance::from_json(const nlohmann::json& j) {
  Provenance p;
  p.tool = j.value("tool", "");
  p.version = j.value("version", "");
  p.git_revision = j.value("git_revision", "");
  p.seed = j.value("seed", std::uint64_t{0});
  p.config = j.value("config", nlohmann::json::object());
  return p;
}

}  // namespace hf::core
