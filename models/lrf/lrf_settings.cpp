#include "models/lrf/lrf_settings.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/setting_limits.hpp"
#include "datasets/core/toml_settings.hpp"

#include <fmt/format.h>
#include <map>
#include <toml++/toml.h>

namespace hf::lrf {

segmentation::HandRegionSettings LrfSettings::hand_region() const {
  segmentation::HandRegionSettings r;
  r.strategy = segmentation::hand_region_strategy(segmentation);
  r.radius_mm = segment_radius_mm;
  return r;
}

void LrfSettings::validate(const std::string& where) const {
  auto check = [&](bool ok, const char* key, const std::string& rule) {
    if (!ok) throw core::Error(fmt::format("{}: setting '{}' must be {}", where, key, rule));
  };
  auto check_int = [&](int v, const char* key, IntRange r) { check(v >= r.lo && v <= r.hi, key, fmt::format("in [{}, {}]", r.lo, r.hi)); };
  check_int(trees, "forest.trees", range::kTrees);
  check_int(max_depth, "forest.max_depth", range::kMaxDepth);
  check_int(candidate_features, "forest.candidate_features", range::kCandidateFeatures);
  check_int(candidate_thresholds, "forest.candidate_thresholds", range::kCandidateThresholds);
  check_int(min_samples_to_split, "forest.min_samples_to_split", range::kMinSamplesToSplit);
  check_int(min_samples_per_child, "forest.min_samples_per_child", range::kMinSamplesPerChild);
  // NaN fails every comparison below, so each check also refuses it.
  check(division_gain_mm2 >= 0 && division_gain_mm2 <= kMaxDivisionGainMm2, "forest.division_gain_mm2", "in [0, 1e6]");
  check(bag_fraction > 0 && bag_fraction <= 10, "forest.bag_fraction", "in (0, 10]");
  check_int(max_scoring_samples, "forest.max_scoring_samples", range::kMaxScoringSamples);
  check(offset_radius_px_m > 0 && offset_radius_px_m <= 1000, "feature.offset_radius_px_m", "in (0, 1000]");
  check(unary_fraction >= 0 && unary_fraction <= 1, "feature.unary_fraction", "in [0, 1]");
  check_int(background_depth_mm, "feature.background_depth_mm", range::kBackgroundDepthMm);
  check(segmentation == "all-valid" || segmentation == "nearest-component" || segmentation == "bottom-edge",
        "segmentation.strategy", "all-valid, nearest-component or bottom-edge (joint-radius reads the ground truth)");
  check(segment_radius_mm > 0 && segment_radius_mm <= 2000, "segmentation.radius_mm", "in (0, 2000]");
  check_int(jitter_copies, "samples.jitter_copies", range::kJitterCopies);
  check(jitter_mm >= 0 && jitter_mm <= kMaxJitterMm, "samples.jitter_mm", "in [0, 200]");
  check_int(subsets, "staging.subsets", range::kSubsets);
  check(subsets != 1, "staging.subsets", "0 (automatic) or at least 2");
  check_int(error_layers, "staging.error_layers", range::kErrorLayers);
  check_int(error_min_samples, "staging.error_min_samples", range::kErrorMinSamples);
  check(bandwidth_mm > 0 && bandwidth_mm <= kMaxBandwidthMm, "inference.bandwidth_mm", "in (0, 1000]");
  check(seed <= core::kMaxSeed, "seed", fmt::format("in [0, {}]", core::kMaxSeed));
}

nlohmann::json LrfSettings::to_json() const {
  return {{"seed", seed},
          {"forest",
           {{"trees", trees},
            {"max_depth", max_depth},
            {"candidate_features", candidate_features},
            {"candidate_thresholds", candidate_thresholds},
            {"min_samples_to_split", min_samples_to_split},
            {"min_samples_per_child", min_samples_per_child},
            {"division_gain_mm2", division_gain_mm2},
            {"bag_fraction", bag_fraction},
            {"max_scoring_samples", max_scoring_samples}}},
          {"feature",
           {{"offset_radius_px_m", offset_radius_px_m}, {"unary_fraction", unary_fraction}, {"background_depth_mm", background_depth_mm}}},
          {"segmentation", {{"strategy", segmentation}, {"radius_mm", segment_radius_mm}}},
          {"samples", {{"jitter_copies", jitter_copies}, {"jitter_mm", jitter_mm}}},
          {"staging",
           {{"subsets", subsets}, {"error_regressor", error_regressor}, {"error_layers", error_layers}, {"error_min_samples", error_min_samples}}},
          {"inference", {{"bandwidth_mm", bandwidth_mm}}}};
}

LrfSettings LrfSettings::from_json(const nlohmann::json& j, const std::string& where) {
  LrfSettings s;
  try {
    s.seed = j.at("seed").get<std::uint64_t>();
    const auto& f = j.at("forest");
    s.trees = f.at("trees"), s.max_depth = f.at("max_depth"), s.candidate_features = f.at("candidate_features");
    s.candidate_thresholds = f.at("candidate_thresholds"), s.min_samples_to_split = f.at("min_samples_to_split");
    s.min_samples_per_child = f.at("min_samples_per_child"), s.division_gain_mm2 = f.at("division_gain_mm2");
    s.bag_fraction = f.at("bag_fraction"), s.max_scoring_samples = f.at("max_scoring_samples");
    const auto& fe = j.at("feature");
    s.offset_radius_px_m = fe.at("offset_radius_px_m"), s.unary_fraction = fe.at("unary_fraction");
    s.background_depth_mm = fe.at("background_depth_mm");
    const auto& sg = j.at("segmentation");
    s.segmentation = sg.at("strategy").get<std::string>(), s.segment_radius_mm = sg.at("radius_mm");
    const auto& sa = j.at("samples");
    s.jitter_copies = sa.at("jitter_copies"), s.jitter_mm = sa.at("jitter_mm");
    const auto& st = j.at("staging");
    s.subsets = st.at("subsets"), s.error_regressor = st.at("error_regressor"), s.error_layers = st.at("error_layers");
    s.error_min_samples = st.at("error_min_samples");
    s.bandwidth_mm = j.at("inference").at("bandwidth_mm");
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: settings are incomplete or mistyped ({})", where, e.what()));
  }
  s.validate(where);
  return s;
}

LrfSettings load_lrf_settings(const std::filesystem::path& toml_path) {
  LrfSettings s;
  namespace into = core::toml_into;
  auto integer = [](int& v, IntRange r) { return into::integer(v, r.lo, r.hi); };
  const std::map<std::string, core::TomlSetter> setters = {
      {"seed", into::integer(s.seed, 0, static_cast<long long>(core::kMaxSeed))},
      {"forest.trees", integer(s.trees, range::kTrees)},
      {"forest.max_depth", integer(s.max_depth, range::kMaxDepth)},
      {"forest.candidate_features", integer(s.candidate_features, range::kCandidateFeatures)},
      {"forest.candidate_thresholds", integer(s.candidate_thresholds, range::kCandidateThresholds)},
      {"forest.min_samples_to_split", integer(s.min_samples_to_split, range::kMinSamplesToSplit)},
      {"forest.min_samples_per_child", integer(s.min_samples_per_child, range::kMinSamplesPerChild)},
      {"forest.division_gain_mm2", into::real(s.division_gain_mm2, 0, kMaxDivisionGainMm2)},
      {"forest.bag_fraction", into::real(s.bag_fraction, 0, 10, true)},
      {"forest.max_scoring_samples", integer(s.max_scoring_samples, range::kMaxScoringSamples)},
      {"feature.offset_radius_px_m", into::real(s.offset_radius_px_m, 0, 1000, true)},
      {"feature.unary_fraction", into::real(s.unary_fraction, 0, 1)},
      {"feature.background_depth_mm", integer(s.background_depth_mm, range::kBackgroundDepthMm)},
      {"segmentation.strategy", into::string(s.segmentation)},
      {"segmentation.radius_mm", into::real(s.segment_radius_mm, 0, 2000, true)},
      {"samples.jitter_copies", integer(s.jitter_copies, range::kJitterCopies)},
      {"samples.jitter_mm", into::real(s.jitter_mm, 0, kMaxJitterMm)},
      {"staging.subsets", integer(s.subsets, range::kSubsets)},
      {"staging.error_regressor", into::boolean(s.error_regressor)},
      {"staging.error_layers", integer(s.error_layers, range::kErrorLayers)},
      {"staging.error_min_samples", integer(s.error_min_samples, range::kErrorMinSamples)},
      {"inference.bandwidth_mm", into::real(s.bandwidth_mm, 0, kMaxBandwidthMm, true)},
  };
  const toml::table root = core::parse_toml_file(toml_path.string());
  core::apply_toml_settings(root, toml_path.string(), setters);
  s.validate(toml_path.string());
  return s;
}

}  // namespace hf::lrf
