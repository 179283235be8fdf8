#include "models/rer/rer_settings.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/setting_limits.hpp"
#include "datasets/core/toml_settings.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <type_traits>

namespace hf::rer {

namespace {

// A setting's closed range [lo, hi] (open at lo when lo_open).
struct Range {
  double lo, hi;
  bool lo_open = false;
};

// One list of (table, key, field, range) for TOML, JSON, the checks and their errors.
template <typename S, typename F>
void visit(S& s, F&& f) {
  const double seed_max = static_cast<double>(core::kMaxSeed);
  f("features", "features_per_joint", s.features.features_per_joint, Range{1, 5000});
  f("features", "radius_mm", s.features.radius_mm, Range{0, 500, true});
  f("features", "seed", s.features.seed, Range{0, seed_max});
  f("cascade", "tiers", s.cascade.tiers, Range{1, 10});
  f("cascade", "step_fraction", s.cascade.step_fraction, Range{0, 1, true});
  f("cascade", "variance_kept", s.cascade.variance_kept, Range{0, 1, true});
  f("cascade", "ridge_lambda", s.cascade.ridge_lambda, Range{0, 1e12});
  f("cascade", "pca_max_samples", s.cascade.pca_max_samples, Range{2, 20000});
  auto& p = s.perturbation;
  f("perturbation", "perturbations_per_frame", p.perturbations_per_frame, Range{1, 1000});
  f("perturbation", "translation_sd_mm", p.translation_sd_mm, Range{0, 200});
  f("perturbation", "rotation_sd_deg", p.rotation_sd_deg, Range{0, 90});
  f("perturbation", "articulation_sd_deg", p.articulation_sd_deg, Range{0, 90});
  f("perturbation", "convergence_max_frames", p.convergence_max_frames, Range{1, 100});
  f("perturbation", "convergence_tolerance_mm", p.convergence_tolerance_mm, Range{0, 100});
  f("perturbation", "seed", p.seed, Range{0, seed_max});
  f("perturbation", "tracked_samples", p.tracked_samples, Range{0, 1});
}

// Keys added after the first model files were written: absent from a stored object, they keep their
// defaults (what those models were trained with).
bool added_later(const std::string& table, const std::string& key) { return table == "perturbation" && key == "tracked_samples"; }

bool in(double v, const Range& r) { return std::isfinite(v) && v <= r.hi && (r.lo_open ? v > r.lo : v >= r.lo); }

}  // namespace

void RerSettings::check(const std::string& who) const {
  visit(*this, [&](const char* table, const char* key, const auto& value, const Range& r) {
    if (!in(static_cast<double>(value), r))
      throw core::Error(fmt::format("{}: {}.{} must be in {}{}, {}], not {}", who, table, key, r.lo_open ? "(" : "[", r.lo, r.hi, value));
  });
}

nlohmann::json RerSettings::to_json() const {
  nlohmann::json j;
  visit(*this, [&](const char* table, const char* key, const auto& value, const Range&) { j[table][key] = value; });
  return j;
}

RerSettings RerSettings::from_toml_file(const std::filesystem::path& path) {
  const toml::table t = core::parse_toml_file(path.string());
  RerSettings s;
  std::map<std::string, core::TomlSetter> setters;
  visit(s, [&](const char* table, const char* key, auto& value, const Range& r) {
    using T = std::decay_t<decltype(value)>;
    const std::string name = fmt::format("{}.{}", table, key);
    if constexpr (std::is_integral_v<T>)
      setters[name] = core::toml_into::integer(value, static_cast<long long>(r.lo), static_cast<long long>(r.hi));
    else
      setters[name] = core::toml_into::real(value, r.lo, r.hi, r.lo_open);
  });
  core::apply_toml_settings(t, path.string(), setters);
  s.check(path.string());
  return s;
}

RerSettings RerSettings::from_json(const nlohmann::json& j, const std::string& who) {
  RerSettings s;
  try {
    visit(s, [&](const char* table, const char* key, auto& value, const Range&) {
      using T = std::decay_t<decltype(value)>;
      if (added_later(table, key) && j.contains(table) && !j.at(table).contains(key)) return;
      value = j.at(table).at(key).get<T>();
    });
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: RER settings: {}", who, e.what()));
  }
  s.check(who);
  return s;
}

}  // namespace hf::rer
