#include "models/forest/hand_parts/rdf_settings.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/setting_limits.hpp"
#include "datasets/hand_parts.hpp"

#include <fmt/format.h>
#include <functional>
#include <map>
#include "datasets/core/toml_settings.hpp"

#include <toml++/toml.h>

namespace hf::forest {

int RdfSettings::class_count() const { return include_background ? datasets::kLabelledPartCount + 1 : datasets::kLabelledPartCount; }

PixelSampling RdfSettings::pixel_sampling() const {
  PixelSampling p;
  p.pixels_per_image = pixels_per_image;
  p.class_count = class_count();
  p.background_depth_mm = static_cast<std::uint16_t>(background_depth_mm);
  p.class_stratified = class_stratified;
  if (segment_radius_mm > 0) {
    p.segmentation.strategy = segmentation::HandRegionStrategy::kJointRadius;
    p.segmentation.radius_mm = segment_radius_mm;
  }
  return p;
}

void RdfSettings::validate(const std::string& where) const {
  auto check = [&](bool ok, const char* key, const std::string& rule) {
    if (!ok) throw core::Error(fmt::format("{}: setting '{}' must be {}", where, key, rule));
  };
  auto check_int = [&](int v, const char* key, RdfIntRange r) {
    check(v >= r.lo && v <= r.hi, key, fmt::format("in [{}, {}]", r.lo, r.hi));
  };
  using namespace rdf_range;
  check_int(trees, "forest.trees", kTrees);
  check_int(max_depth, "forest.max_depth", kMaxDepth);
  check_int(candidate_features, "forest.candidate_features", kCandidateFeatures);
  check_int(candidate_thresholds, "forest.candidate_thresholds", kCandidateThresholds);
  check_int(min_samples_to_split, "forest.min_samples_to_split", kMinSamplesToSplit);
  check_int(min_samples_per_child, "forest.min_samples_per_child", kMinSamplesPerChild);
  // NaN fails every comparison below, so each check also refuses it.
  check(min_gain_bits >= 0 && min_gain_bits <= 100, "forest.min_gain_bits", "in [0, 100]");
  check(bag_fraction > 0 && bag_fraction <= 10, "forest.bag_fraction", "in (0, 10]");
  check_int(max_scoring_samples, "forest.max_scoring_samples", kMaxScoringSamples);
  check(offset_radius_px_m > 0 && offset_radius_px_m <= 1000, "feature.offset_radius_px_m", "in (0, 1000]");
  check(unary_fraction >= 0 && unary_fraction <= 1, "feature.unary_fraction", "in [0, 1]");
  check_int(background_depth_mm, "feature.background_depth_mm", kBackgroundDepthMm);
  check_int(pixels_per_image, "pixels.pixels_per_image", kPixelsPerImage);
  check(segment_radius_mm >= 0 && segment_radius_mm <= 1000, "pixels.segment_radius_mm", "in [0, 1000] (0: all)");
  check(posterior_filter_radius_mm >= 0 && posterior_filter_radius_mm <= 200, "inference.posterior_filter_radius_mm",
        "in [0, 200] (0: off)");
  check(posterior_filter_depth_gate_mm > 0 && posterior_filter_depth_gate_mm <= 1000, "inference.posterior_filter_depth_gate_mm",
        "in (0, 1000]");
  check(seed <= core::kMaxSeed, "seed", fmt::format("in [0, {}]", core::kMaxSeed));
}

nlohmann::json RdfSettings::to_json() const {
  return {{"seed", seed},
          {"forest",
           {{"trees", trees},
            {"max_depth", max_depth},
            {"candidate_features", candidate_features},
            {"candidate_thresholds", candidate_thresholds},
            {"min_samples_to_split", min_samples_to_split},
            {"min_samples_per_child", min_samples_per_child},
            {"min_gain_bits", min_gain_bits},
            {"bag_fraction", bag_fraction},
            {"max_scoring_samples", max_scoring_samples}}},
          {"feature",
           {{"offset_radius_px_m", offset_radius_px_m},
            {"unary_fraction", unary_fraction},
            {"background_depth_mm", background_depth_mm}}},
          {"pixels",
           {{"pixels_per_image", pixels_per_image},
            {"include_background", include_background},
            {"balance_classes", balance_classes},
            {"class_stratified", class_stratified},
            {"segment_radius_mm", segment_radius_mm}}},
          {"inference",
           {{"posterior_filter_radius_mm", posterior_filter_radius_mm},
            {"posterior_filter_depth_gate_mm", posterior_filter_depth_gate_mm}}}};
}

RdfSettings RdfSettings::from_json(const nlohmann::json& j, const std::string& where) {
  RdfSettings s;
  try {
    s.seed = j.at("seed").get<std::uint64_t>();
    const auto& f = j.at("forest");
    s.trees = f.at("trees"), s.max_depth = f.at("max_depth"), s.candidate_features = f.at("candidate_features");
    s.candidate_thresholds = f.at("candidate_thresholds"), s.min_samples_to_split = f.at("min_samples_to_split");
    s.min_samples_per_child = f.at("min_samples_per_child"), s.min_gain_bits = f.at("min_gain_bits");
    s.bag_fraction = f.at("bag_fraction");
    s.max_scoring_samples = f.value("max_scoring_samples", 0);  // absent in files written before the setting
    const auto& fe = j.at("feature");
    s.offset_radius_px_m = fe.at("offset_radius_px_m"), s.background_depth_mm = fe.at("background_depth_mm");
    s.unary_fraction = fe.value("unary_fraction", 0.0);  // absent in files written before the setting
    const auto& p = j.at("pixels");
    s.pixels_per_image = p.at("pixels_per_image"), s.include_background = p.at("include_background");
    s.balance_classes = p.at("balance_classes"), s.segment_radius_mm = p.at("segment_radius_mm");
    s.class_stratified = p.value("class_stratified", false);  // absent in files written before the setting
    if (j.contains("inference")) {  // absent in files written before the posterior filter: off
      const auto& in = j.at("inference");
      s.posterior_filter_radius_mm = in.at("posterior_filter_radius_mm");
      s.posterior_filter_depth_gate_mm = in.at("posterior_filter_depth_gate_mm");
    }
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: settings are incomplete or mistyped ({})", where, e.what()));
  }
  s.validate(where);
  return s;
}

namespace {
using Setter = core::TomlSetter;
}  // namespace

namespace {
RdfSettings rdf_settings_from(const toml::table& root, const std::string& source) {
  RdfSettings s;
  const std::map<std::string, Setter> setters = {
      {"seed", core::toml_into::integer(s.seed, 0, static_cast<long long>(core::kMaxSeed))},
      {"forest.trees", core::toml_into::integer(s.trees, rdf_range::kTrees.lo, rdf_range::kTrees.hi)},
      {"forest.max_depth", core::toml_into::integer(s.max_depth, rdf_range::kMaxDepth.lo, rdf_range::kMaxDepth.hi)},
      {"forest.candidate_features", core::toml_into::integer(s.candidate_features, rdf_range::kCandidateFeatures.lo, rdf_range::kCandidateFeatures.hi)},
      {"forest.candidate_thresholds", core::toml_into::integer(s.candidate_thresholds, rdf_range::kCandidateThresholds.lo, rdf_range::kCandidateThresholds.hi)},
      {"forest.min_samples_to_split", core::toml_into::integer(s.min_samples_to_split, rdf_range::kMinSamplesToSplit.lo, rdf_range::kMinSamplesToSplit.hi)},
      {"forest.min_samples_per_child", core::toml_into::integer(s.min_samples_per_child, rdf_range::kMinSamplesPerChild.lo, rdf_range::kMinSamplesPerChild.hi)},
      {"forest.min_gain_bits", core::toml_into::real(s.min_gain_bits, 0, 100)},
      {"forest.bag_fraction", core::toml_into::real(s.bag_fraction, 0, 10, true)},
      {"forest.max_scoring_samples", core::toml_into::integer(s.max_scoring_samples, rdf_range::kMaxScoringSamples.lo, rdf_range::kMaxScoringSamples.hi)},
      {"feature.offset_radius_px_m", core::toml_into::real(s.offset_radius_px_m, 0, 1000, true)},
      {"feature.background_depth_mm", core::toml_into::integer(s.background_depth_mm, rdf_range::kBackgroundDepthMm.lo, rdf_range::kBackgroundDepthMm.hi)},
      {"feature.unary_fraction", core::toml_into::real(s.unary_fraction, 0, 1)},
      {"pixels.pixels_per_image", core::toml_into::integer(s.pixels_per_image, rdf_range::kPixelsPerImage.lo, rdf_range::kPixelsPerImage.hi)},
      {"pixels.include_background", core::toml_into::boolean(s.include_background)},
      {"pixels.balance_classes", core::toml_into::boolean(s.balance_classes)},
      {"pixels.class_stratified", core::toml_into::boolean(s.class_stratified)},
      {"pixels.segment_radius_mm", core::toml_into::real(s.segment_radius_mm, 0, 1000)},
      {"inference.posterior_filter_radius_mm", core::toml_into::real(s.posterior_filter_radius_mm, 0, 200)},
      {"inference.posterior_filter_depth_gate_mm", core::toml_into::real(s.posterior_filter_depth_gate_mm, 0, 1000, true)},
  };
  core::apply_toml_settings(root, source, setters);
  s.validate(source);
  return s;
}
}  // namespace

RdfSettings load_rdf_settings(const std::filesystem::path& toml_path) {
  return rdf_settings_from(core::parse_toml_file(toml_path.string()), toml_path.string());
}

RdfSettings parse_rdf_settings(std::string_view toml_text, const std::string& source_name) {
  return rdf_settings_from(core::parse_toml_text(toml_text, source_name), source_name);
}

}  // namespace hf::forest
