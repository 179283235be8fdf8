#pragma once
// Every setting of the per-pixel hand-part forest, with its meaning and default. The defaults are
// sized for a 2-core machine (a few minutes of training); the values of the papers are kept as
// reference points (Keskin et al. ECCV 2012 / the guided-optimisation paper's RDF):
//
//   setting                   default   paper    meaning
//   forest.trees                  3        3     number of trees
//   forest.max_depth             20       20     depth of the deepest leaf (root = 0)
//   forest.candidate_features   200     2000     depth-difference features drawn per node
//   forest.candidate_thresholds  12       —      thresholds tried per feature (from node responses)
//   forest.min_samples_to_split  20       —      smaller nodes become leaves
//   forest.min_samples_per_child  5       —      splits leaving fewer samples are rejected
//   forest.min_gain_bits       1e-4       —      smaller best gains make a leaf
//   forest.bag_fraction         1.0       —      images per tree, drawn with replacement, × frame count
//   forest.max_scoring_samples    0       —      larger nodes score their splits on this many random
//                                                 samples, then partition all (0: score on all samples)
//   feature.offset_radius_px_m  27.5      60     offsets uniform in a disc of this radius (pixel·metres)
//   feature.unary_fraction      0.5       0      share of features with v = 0: I(x+u/I(x)) - I(x)
//
// The paper's 60 px·m is a 114 mm radius on the 640x480 Kinect it used (f = 525 px) but 250 mm on
// ICVL's 320x240 camera (f = 241 px), wider than the hand; 27.5 px·m is the same metric radius on
// ICVL. Radius 27.5 with unary features gave the better held-out accuracy on the demo frames
// (train/configs/synth_demo.toml; the figures are in train/docs/accuracy.md and README.md).
//   feature.background_depth_mm 10000     —      depth read by off-image / invalid / background probes
//   pixels.pixels_per_image     500    10000     reservoir-sampled training pixels per frame
//   pixels.include_background  false      —      also learn label 17 (background) as a class
//   pixels.balance_classes     true       —      weight classes by inverse frequency in gain and leaves
//   pixels.class_stratified   false       —      share each frame's pixel budget among its classes (see
//                                                 pixel_training_set.hpp) instead of sampling uniformly
//   pixels.segment_radius_mm      0       —      hand = valid pixels within this 3D radius of the joints' centre (0: all)
//   inference.posterior_filter_radius_mm  0  —   depth-gated box filter of the posteriors before the
//                                                 argmax (posterior_filter.hpp); 0: Eq. (5) on Eq. (4) as is
//   inference.posterior_filter_depth_gate_mm 15 — neighbours further in depth do not vote
//   seed                          1       —      the run's seed (bagging, pixel sampling, candidates)
#include "models/forest/hand_parts/pixel_training_set.hpp"
#include "models/forest/hand_parts/posterior_filter.hpp"

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

namespace hf::forest {

// The valid range of each whole-number setting, [lo, hi]: one definition that validate(), the TOML
// reader and hf-train's flags all check.
struct RdfIntRange {
  int lo, hi;
};
namespace rdf_range {
inline constexpr RdfIntRange kTrees{1, 1000};
inline constexpr RdfIntRange kMaxDepth{0, 40};
// Features drawn per node: each is scored on every sample of the node; 100000 is 50 times the paper's.
inline constexpr RdfIntRange kCandidateFeatures{1, 100'000};
inline constexpr RdfIntRange kCandidateThresholds{1, 1000};
inline constexpr RdfIntRange kMinSamplesToSplit{2, 1 << 30};
inline constexpr RdfIntRange kMinSamplesPerChild{1, 1 << 30};
inline constexpr RdfIntRange kMaxScoringSamples{0, 1 << 30};  // 0: all samples
inline constexpr RdfIntRange kBackgroundDepthMm{1000, 65535};
// Pixels sampled per frame: more than a VGA frame's 307200 pixels cannot be drawn.
inline constexpr RdfIntRange kPixelsPerImage{1, 1 << 20};
}  // namespace rdf_range

struct RdfSettings {
  int trees = 3;
  int max_depth = 20;
  int candidate_features = 200;
  int candidate_thresholds = 12;
  int min_samples_to_split = 20;
  int min_samples_per_child = 5;
  double min_gain_bits = 1e-4;
  double bag_fraction = 1.0;
  int max_scoring_samples = 0;
  double offset_radius_px_m = 27.5;
  double unary_fraction = 0.5;
  int background_depth_mm = 10000;
  int pixels_per_image = 500;
  bool include_background = false;
  bool balance_classes = true;
  bool class_stratified = false;
  double segment_radius_mm = 0.0;
  double posterior_filter_radius_mm = 0.0;
  double posterior_filter_depth_gate_mm = 15.0;
  std::uint64_t seed = 1;

  int class_count() const;  // 17 hand parts + forearm, 18 with background
  PixelSampling pixel_sampling() const;
  PosteriorFilter posterior_filter() const { return {posterior_filter_radius_mm, posterior_filter_depth_gate_mm}; }
  // Throws hf::core::Error naming `where` and the first out-of-range setting.
  void validate(const std::string& where) const;
  nlohmann::json to_json() const;
  static RdfSettings from_json(const nlohmann::json& j, const std::string& where);
};

// Reads a TOML file over the defaults; unknown keys, wrong types and out-of-range values give an
// hf::core::Error naming the file, the line and the key.
RdfSettings load_rdf_settings(const std::filesystem::path& toml_path);
// The same for TOML text (hf-train's built-in train/configs/rdf_default.toml); `source_name` names it in errors.
RdfSettings parse_rdf_settings(std::string_view toml_text, const std::string& source_name);

}  // namespace hf::forest
