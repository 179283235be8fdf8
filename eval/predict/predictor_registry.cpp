#include "eval/predict/predictor_registry.hpp"

#include "datasets/core/error.hpp"
#include "models/model_file.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace hf::predict {

namespace {
// Function-local, so that registrations from other files' static initialisers find it constructed.
std::vector<PredictorFamily>& families() {
  static std::vector<PredictorFamily> all;
  return all;
}

std::vector<std::string> kinds() {
  std::vector<std::string> k;
  for (const PredictorFamily& f : families()) k.push_back(f.kind);
  return k;
}
}  // namespace

bool register_predictor_family(PredictorFamily family) {
  std::vector<PredictorFamily>& all = families();
  for (const PredictorFamily& f : all) {
    if (f.kind == family.kind) throw core::Error(fmt::format("predictor family for kind '{}' registered twice", f.kind));
    if (!family.untrained_method.empty() && f.untrained_method == family.untrained_method)
      throw core::Error(fmt::format("untrained method '{}' registered twice", f.untrained_method));
  }
  const auto at = std::lower_bound(all.begin(), all.end(), family.kind,
                                   [](const PredictorFamily& f, const std::string& kind) { return f.kind < kind; });
  all.insert(at, std::move(family));
  return true;
}

const std::vector<PredictorFamily>& predictor_families() { return families(); }

const PredictorFamily& predictor_family_for_model(const std::filesystem::path& model) {
  const std::string kind = models::read_model_kind(model);
  for (const PredictorFamily& f : families())
    if (f.kind == kind) return f;
  throw core::Error(fmt::format("{}: no predictor for model kind '{}' (known kinds: {})", model.string(), kind,
                          fmt::join(kinds(), ", ")));
}

const PredictorFamily& predictor_family_for_method(std::string_view method) {
  for (const PredictorFamily& f : families())
    if (!f.untrained_method.empty() && f.untrained_method == method) return f;
  throw core::Error(fmt::format("no untrained method '{}' (known: {})", method, fmt::join(untrained_methods(), ", ")));
}

std::vector<std::string> untrained_methods() {
  std::vector<std::string> m;
  for (const PredictorFamily& f : families())
    if (!f.untrained_method.empty()) m.push_back(f.untrained_method);
  return m;
}

}  // namespace hf::predict
