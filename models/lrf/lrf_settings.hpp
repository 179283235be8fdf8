#pragma once
// Every setting of the Latent Regression Forest (Tang, Chang, Tejani, Kim, CVPR 2014, §4.2), with its
// meaning, range and default. The TOML reader, validate() and hf-train lrf's flags check the same
// ranges (range:: below).
//
//   setting                        default  meaning
//   forest.trees                       16   number of trees (paper: 16)
//   forest.max_depth                   16   depth of a stage's split nodes below its root (root = 0)
//   forest.candidate_features         200   Eq. 5 features drawn per split node (paper: 2000)
//   forest.candidate_thresholds        12   thresholds tried per feature
//   forest.min_samples_to_split         8   smaller nodes become division nodes
//   forest.min_samples_per_child        3   splits leaving fewer samples are rejected
//   forest.division_gain_mm2            1   a node whose best Eq. 6 gain is below this becomes a division
//                                           node (paper: (10 mm)² = 100; measured here: 100 leaves a stage
//                                           ~20 split nodes and 2.5 mm more error, models/lrf/README.md)
//   forest.bag_fraction               1.0   frames per tree, drawn with replacement, × frame count
//   forest.max_scoring_samples          0   larger nodes score on this many random samples (0: all)
//   feature.offset_radius_px_m         40   Eq. 5 offsets uniform in a disc of this radius (pixel·metres of
//                                           the training camera), normalised by 1 / I(ρ0)
//   feature.unary_fraction            0.5   share of features with v = 0
//   feature.background_depth_mm     10000   what off-hand probes read
//   segmentation.strategy   nearest-component   how ρ0's pixels are found (models/segmentation)
//   segmentation.radius_mm            200   the segmentation's radius
//   samples.jitter_copies               4   per frame and stage, extra samples at a jittered vertex position
//   samples.jitter_mm                  10   the jitter, uniform in a cube of ± this
//   staging.subsets                     2   D of Algorithm 1 (0: the LTM's stage levels + 1, so that every
//                                           level d has a validation subset S_{d+1}: the root then learns
//                                           from 1/D of the frames; 2: the root from S_0 with its error
//                                           regressor on S_1, every deeper stage from all frames)
//   staging.error_regressor          true   grow the error regressor's layers on S_{d+1}
//   staging.error_layers                3   depth of the error regressor's layers below a division node
//   staging.error_min_samples          10   validation samples a division node needs to grow them
//   inference.bandwidth_mm             15   mean-shift bandwidth of the trees' votes
//   seed                                1   bagging, subsets, jitter, node candidates
#include "models/segmentation/hand_region.hpp"

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace hf::lrf {

inline constexpr const char* kLrfKind = "lrf";

struct IntRange {
  int lo, hi;
};
namespace range {
inline constexpr IntRange kTrees{1, 1000};
inline constexpr IntRange kMaxDepth{0, 40};
inline constexpr IntRange kCandidateFeatures{1, 100'000};
inline constexpr IntRange kCandidateThresholds{1, 1000};
inline constexpr IntRange kMinSamplesToSplit{2, 1 << 30};
inline constexpr IntRange kMinSamplesPerChild{1, 1 << 30};
inline constexpr IntRange kMaxScoringSamples{0, 1 << 30};
inline constexpr IntRange kBackgroundDepthMm{1000, 65535};
inline constexpr IntRange kJitterCopies{0, 100};
inline constexpr IntRange kSubsets{0, 64};
inline constexpr IntRange kErrorLayers{0, 20};
inline constexpr IntRange kErrorMinSamples{1, 1 << 30};
}  // namespace range
inline constexpr double kMaxDivisionGainMm2 = 1e6;
inline constexpr double kMaxJitterMm = 200;
inline constexpr double kMaxBandwidthMm = 1000;

struct LrfSettings {
  int trees = 16;
  int max_depth = 16;
  int candidate_features = 200;
  int candidate_thresholds = 12;
  int min_samples_to_split = 8;
  int min_samples_per_child = 3;
  double division_gain_mm2 = 1;
  double bag_fraction = 1.0;
  int max_scoring_samples = 0;
  double offset_radius_px_m = 40;
  double unary_fraction = 0.5;
  int background_depth_mm = 10000;
  std::string segmentation = "nearest-component";
  double segment_radius_mm = 200;
  int jitter_copies = 4;
  double jitter_mm = 10;
  int subsets = 2;
  bool error_regressor = true;
  int error_layers = 3;
  int error_min_samples = 10;
  double bandwidth_mm = 15;
  std::uint64_t seed = 1;

  segmentation::HandRegionSettings hand_region() const;
  // Throws hf::core::Error naming `where` and the first out-of-range setting.
  void validate(const std::string& where) const;
  nlohmann::json to_json() const;
  static LrfSettings from_json(const nlohmann::json& j, const std::string& where);
};

// Reads a TOML file over the defaults; unknown keys, wrong types and out-of-range values give an
// hf::core::Error naming the file, the line and the key.
LrfSettings load_lrf_settings(const std::filesystem::path& toml_path);

}  // namespace hf::lrf
