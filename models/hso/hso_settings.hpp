#pragma once
// Every setting of HSO (Tang, Taylor, Kohli, Keskin, Kim, Shotton, ICCV 2015), its meaning, default
// and range. Training settings are fixed in the model file; the search settings are the model's
// defaults, which hf-predict's --hso-* flags may override.
//
//   setting                      default  range          meaning
//   forest.trees                      3   [1, 100]       trees per partial pose's forest (paper: 3)
//   forest.max_depth                 16   [0, 40]        depth of the deepest leaf
//   forest.candidate_features       200   [1, 100000]    Eq. 5 features drawn per node
//   forest.candidate_thresholds      12   [1, 1000]      thresholds tried per feature
//   forest.min_samples_to_split      10   [2, 2^30]      smaller nodes become leaves
//   forest.min_samples_per_child      3   [1, 2^30]      splits leaving fewer samples are rejected
//   forest.min_gain_mm2            1e-3   [0, 1e9]       smaller best gains (Eq. 6) make a leaf
//   forest.bag_fraction             1.0   (0, 10]        images per tree (with replacement) × image count
//   feature.offset_radius_px_m       30   (0, 10000]     Eq. 5 offsets uniform in a disc (pixel·metres)
//   feature.unary_fraction          0.5   [0, 1]         share of features with v = 0
//   feature.background_depth_mm   10000   [1000, 65535]  what off-hand probes read
//   segmentation.strategy   nearest-component            the hand's pixels (models/segmentation)
//   segmentation.radius_mm          200   (0, 2000]
//   samples.per_image                 5   [1, 100]       samples of one partial pose per training image
//   samples.jitter_px                 5   [0, 50]        p_l's projection jittered uniformly by ± this
//   leaves.bandwidth_mm              10   (0, 1000]      mean shift of ζ in a leaf
//   leaves.max_clusters               3   [1, 16]        mixture components kept per leaf
//   search.hypotheses (N)            10   [1, 1000]      full hypotheses ranked by the golden energy
//   search.samples (M)               30   [1, 10000]     samples per partial pose, silver-best kept
//   silver.truncation_px             10   (0, 1000]      Eq. 3: distance transform truncation
//   silver.wrist_tau1_mm             15   [0, 1000]      Eq. 4: safe zone in front of the surface, wrist
//   silver.tau1_mm                    5   [0, 1000]      Eq. 4: the same for every other joint
//   silver.tau2_mm                  250   [0, 5000]      Eq. 4: safe zone behind the surface
//   silver.alpha_mm                  10   (0, 1000]      Eq. 4: depth excess of one unit of energy
//   golden.truncation_mm            100   (0, 10000]     Eq. 1: τ of the truncated L1 difference
//   seed                              1                  jitter, bagging, candidates; the search's draws
#include "models/segmentation/hand_region.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::hso {

struct IntRange {
  int lo, hi;
};
namespace range {
inline constexpr IntRange kTrees{1, 100};
inline constexpr IntRange kMaxDepth{0, 40};
inline constexpr IntRange kCandidateFeatures{1, 100'000};
inline constexpr IntRange kCandidateThresholds{1, 1000};
inline constexpr IntRange kMinSamplesToSplit{2, 1 << 30};
inline constexpr IntRange kMinSamplesPerChild{1, 1 << 30};
inline constexpr IntRange kBackgroundDepthMm{1000, 65535};
inline constexpr IntRange kSamplesPerImage{1, 100};
inline constexpr IntRange kMaxClusters{1, 16};
inline constexpr IntRange kHypotheses{1, 1000};
inline constexpr IntRange kSamples{1, 10'000};
}  // namespace range

struct SilverSettings {
  double truncation_px = 10, wrist_tau1_mm = 15, tau1_mm = 5, tau2_mm = 250, alpha_mm = 10;
};

struct SearchSettings {
  int hypotheses = 10;  // N
  int samples = 30;     // M
  SilverSettings silver;
  double golden_truncation_mm = 100;
};

struct HsoSettings {
  int trees = 3;
  int max_depth = 16;
  int candidate_features = 200;
  int candidate_thresholds = 12;
  int min_samples_to_split = 10;
  int min_samples_per_child = 3;
  double min_gain_mm2 = 1e-3;
  double bag_fraction = 1.0;
  double offset_radius_px_m = 30;
  double unary_fraction = 0.5;
  int background_depth_mm = 10000;
  std::string segmentation = "nearest-component";
  double segment_radius_mm = 200;
  int samples_per_image = 5;
  double jitter_px = 5;
  double bandwidth_mm = 10;
  int max_clusters = 3;
  SearchSettings search;
  std::uint64_t seed = 1;

  segmentation::HandRegionSettings hand_region() const;
  // Throws hf::core::Error naming `where` and the first setting out of its range.
  void validate(const std::string& where) const;
  nlohmann::json to_json() const;
  static HsoSettings from_json(const nlohmann::json& j, const std::string& where);
};

void validate_search(const SearchSettings& s, const std::string& where);

}  // namespace hf::hso
