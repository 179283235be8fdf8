#include "models/hso/hso_settings.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::hso {

namespace {
void check_int(const std::string& where, const char* name, int v, IntRange r) {
  if (v < r.lo || v > r.hi) throw core::Error(fmt::format("{}: {} is {}, must be in [{}, {}]", where, name, v, r.lo, r.hi));
}
void check_real(const std::string& where, const char* name, double v, double lo, double hi, bool lo_open) {
  if (!std::isfinite(v) || v < lo || v > hi || (lo_open && v == lo))
    throw core::Error(fmt::format("{}: {} is {}, must be in {}{}, {}]", where, name, v, lo_open ? "(" : "[", lo, hi));
}
}  // namespace

segmentation::HandRegionSettings HsoSettings::hand_region() const {
  segmentation::HandRegionSettings r;
  r.strategy = segmentation::hand_region_strategy(segmentation);
  r.radius_mm = segment_radius_mm;
  return r;
}

void validate_search(const SearchSettings& s, const std::string& where) {
  check_int(where, "search.hypotheses", s.hypotheses, range::kHypotheses);
  check_int(where, "search.samples", s.samples, range::kSamples);
  check_real(where, "silver.truncation_px", s.silver.truncation_px, 0, 1000, true);
  check_real(where, "silver.wrist_tau1_mm", s.silver.wrist_tau1_mm, 0, 1000, false);
  check_real(where, "silver.tau1_mm", s.silver.tau1_mm, 0, 1000, false);
  check_real(where, "silver.tau2_mm", s.silver.tau2_mm, 0, 5000, false);
  check_real(where, "silver.alpha_mm", s.silver.alpha_mm, 0, 1000, true);
  check_real(where, "golden.truncation_mm", s.golden_truncation_mm, 0, 10000, true);
}

void HsoSettings::validate(const std::string& where) const {
  check_int(where, "forest.trees", trees, range::kTrees);
  check_int(where, "forest.max_depth", max_depth, range::kMaxDepth);
  check_int(where, "forest.candidate_features", candidate_features, range::kCandidateFeatures);
  check_int(where, "forest.candidate_thresholds", candidate_thresholds, range::kCandidateThresholds);
  check_int(where, "forest.min_samples_to_split", min_samples_to_split, range::kMinSamplesToSplit);
  check_int(where, "forest.min_samples_per_child", min_samples_per_child, range::kMinSamplesPerChild);
  check_real(where, "forest.min_gain_mm2", min_gain_mm2, 0, 1e9, false);
  check_real(where, "forest.bag_fraction", bag_fraction, 0, 10, true);
  check_real(where, "feature.offset_radius_px_m", offset_radius_px_m, 0, 10000, true);
  check_real(where, "feature.unary_fraction", unary_fraction, 0, 1, false);
  check_int(where, "feature.background_depth_mm", background_depth_mm, range::kBackgroundDepthMm);
  const segmentation::HandRegionStrategy strategy = segmentation::hand_region_strategy(segmentation);  // throws for unknown names
  if (strategy == segmentation::HandRegionStrategy::kJointRadius)
    throw core::Error(fmt::format("{}: segmentation.strategy 'joint-radius' reads the ground truth; HSO segments from the depth alone", where));
  check_real(where, "segmentation.radius_mm", segment_radius_mm, 0, 2000, true);
  check_int(where, "samples.per_image", samples_per_image, range::kSamplesPerImage);
  check_real(where, "samples.jitter_px", jitter_px, 0, 50, false);
  check_real(where, "leaves.bandwidth_mm", bandwidth_mm, 0, 1000, true);
  check_int(where, "leaves.max_clusters", max_clusters, range::kMaxClusters);
  validate_search(search, where);
}

nlohmann::json HsoSettings::to_json() const {
  return {{"forest", {{"trees", trees}, {"max_depth", max_depth}, {"candidate_features", candidate_features},
                      {"candidate_thresholds", candidate_thresholds}, {"min_samples_to_split", min_samples_to_split},
                      {"min_samples_per_child", min_samples_per_child}, {"min_gain_mm2", min_gain_mm2}, {"bag_fraction", bag_fraction}}},
          {"feature", {{"offset_radius_px_m", offset_radius_px_m}, {"unary_fraction", unary_fraction}, {"background_depth_mm", background_depth_mm}}},
          {"segmentation", {{"strategy", segmentation}, {"radius_mm", segment_radius_mm}}},
          {"samples", {{"per_image", samples_per_image}, {"jitter_px", jitter_px}}},
          {"leaves", {{"bandwidth_mm", bandwidth_mm}, {"max_clusters", max_clusters}}},
          {"search", {{"hypotheses", search.hypotheses}, {"samples", search.samples}}},
          {"silver", {{"truncation_px", search.silver.truncation_px}, {"wrist_tau1_mm", search.silver.wrist_tau1_mm},
                      {"tau1_mm", search.silver.tau1_mm}, {"tau2_mm", search.silver.tau2_mm}, {"alpha_mm", search.silver.alpha_mm}}},
          {"golden", {{"truncation_mm", search.golden_truncation_mm}}},
          {"seed", seed}};
}

HsoSettings HsoSettings::from_json(const nlohmann::json& j, const std::string& where) {
  HsoSettings s;
  try {
    const auto& f = j.at("forest");
    s.trees = f.at("trees"), s.max_depth = f.at("max_depth"), s.candidate_features = f.at("candidate_features");
    s.candidate_thresholds = f.at("candidate_thresholds"), s.min_samples_to_split = f.at("min_samples_to_split");
    s.min_samples_per_child = f.at("min_samples_per_child"), s.min_gain_mm2 = f.at("min_gain_mm2"), s.bag_fraction = f.at("bag_fraction");
    const auto& fe = j.at("feature");
    s.offset_radius_px_m = fe.at("offset_radius_px_m"), s.unary_fraction = fe.at("unary_fraction");
    s.background_depth_mm = fe.at("background_depth_mm");
    s.segmentation = j.at("segmentation").at("strategy").get<std::string>(), s.segment_radius_mm = j.at("segmentation").at("radius_mm");
    s.samples_per_image = j.at("samples").at("per_image"), s.jitter_px = j.at("samples").at("jitter_px");
    s.bandwidth_mm = j.at("leaves").at("bandwidth_mm"), s.max_clusters = j.at("leaves").at("max_clusters");
    s.search.hypotheses = j.at("search").at("hypotheses"), s.search.samples = j.at("search").at("samples");
    const auto& si = j.at("silver");
    s.search.silver = {si.at("truncation_px"), si.at("wrist_tau1_mm"), si.at("tau1_mm"), si.at("tau2_mm"), si.at("alpha_mm")};
    s.search.golden_truncation_mm = j.at("golden").at("truncation_mm");
    s.seed = j.at("seed");
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: {}", where, e.what()));
  }
  s.validate(where);
  return s;
}

}  // namespace hf::hso
