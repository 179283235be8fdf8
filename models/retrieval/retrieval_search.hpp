#pragma once
// The hierarchical search of one frame (thesis §4–5, on depth), in four stages, each the previous
// plus one step (the ablation runs each):
//   kd-tree   the normalised query's tiny image, PCA-reduced, and its K nearest small-database
//             entries in the kd-tree; the nearest one's pose;
//   chamfer   the K re-ranked by chamfer distance c_i of their edge images to the query's (§4.2);
//             the best one's pose;
//   blend     the best R by chamfer, weighted by the silhouette likelihood w_i = exp(−c_i² / 2τ²),
//             clustered by k-means (OpenCV) on their PCA-reduced poses into M clusters; each
//             cluster's blended pose q_c = Σ w_i q_i / Σ w_i scores Σ w_i · ω_c with the temporal weight
//             ω_c = exp(−|q_c − q_{t−1}|² / 2σ²) (§5.2); the best-scoring cluster's q_c;
//   refine    per cluster, the S large-database entries nearest q_c in pose space, with importance
//             weights w_s ∝ exp(−c_s² / 2τ²) · ω_s (§5.3: silhouette likelihood times the temporal
//             prior); then Levenberg–Marquardt from the chosen q_c on
//               E(q) = ω_prior Σ_s w_s (1 − exp(−|q − q_s|² / 2h²))
//                      + ω_smooth (|q − q_{t−1}|² + |q − q_{t−2}|²) / σ_s²,
//             the kernel prior over the weighted samples and the smoothness against the previous
//             two frames (those there are); our own small LM (levenberg_marquardt.hpp). The
//             smoothness pulls towards the previous poses themselves, not their constant-velocity
//             extrapolation 2 q_{t−1} − q_{t−2}: fed back frame after frame, that drifts.
// A pose q is the 3J joint coordinates relative to the hand's centroid ρ0 (mm), and |q − q'|² the
// mean squared joint distance (mm², per joint), so σ, h and σ_s are per-joint distances in mm.
// The temporal state resets at a new sequence and when the hand leaves the frame.
#include "models/retrieval/chamfer.hpp"
#include "models/retrieval/retrieval_database.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hf::retrieval {

enum class SearchStage { kKdTree, kChamfer, kBlend, kRefine };
SearchStage search_stage(const std::string& name);  // "kdtree", "chamfer", "blend", "refine"
std::string to_string(SearchStage s);
std::vector<std::string> search_stage_names();

struct SearchSettings {
  SearchStage stage = SearchStage::kRefine;
  int neighbours = 64;               // K, the kd-tree's neighbours
  int rerank_keep = 16;              // R, the best by chamfer that are clustered
  int clusters = 3;                  // M
  double chamfer_sigma_px = 1.0;     // τ of the silhouette likelihood
  double temporal_sigma_mm = 25.0;   // σ of ω
  int samples_per_cluster = 16;      // S
  double kernel_mm = 10.0;           // h of the kernel prior
  double prior_weight = 1.0;         // ω_prior
  double smooth_weight = 0.0;        // ω_smooth (0: measured best; the previous poses carry the search's own errors)
  double smooth_sigma_mm = 20.0;     // σ_s
  int lm_iterations = 10;
  double appearance_weight = 0.2;    // α: re-rank by c_i + α · RMS tiny-depth difference (levels; 0 = chamfer alone)

  nlohmann::json to_json() const;
  // Throws hf::core::Error naming `who` and the setting when a value is out of range.
  void check(const std::string& who) const;
};

struct SearchResult {
  bool hand = false;                    // false: no hand segmented; no pose
  Eigen::Vector3d centre_mm{0, 0, 0};   // ρ0
  Eigen::VectorXf pose_mm;              // 3J joints relative to ρ0
  std::uint32_t best_small = 0;         // the small entry the kd-tree (or chamfer) ranked first
  float best_chamfer_px = 0;            // its chamfer distance (chamfer stage and later)
  std::size_t samples = 0;              // large-database samples the refinement weighed
};

// Mean squared joint distance between two poses (mm² per joint).
double pose_distance_sq(const Eigen::Ref<const Eigen::VectorXf>& a, const Eigen::Ref<const Eigen::VectorXf>& b);

// How the refinement scores its samples. By default (nullptr) the query's transform is ours and each
// sample's chamfer distance comes from chamfer_to_candidate, without the sample's transform; given a
// function, the query's and every sample's full transform are computed by it and compared by
// chamfer_distance, as the search did before (the bench measures both; the values are the same).
using DistanceTransformFunction = DistanceImage (*)(const EdgeImage&);

// The search over one database, with the temporal state of one sequence. One thread at a time.
class RetrievalTracker {
 public:
  RetrievalTracker(const RetrievalDatabase& db, const SearchIndex& index, SearchSettings settings,
                   DistanceTransformFunction transform = nullptr);
  // A new sequence: forget the previous frames.
  void reset();
  // The pose of `frame` (its hand found by the database's segmentation).
  SearchResult track(const datasets::Frame& frame);
  // The stages after the hand's normalisation (what tests drive with a database entry's own image).
  SearchResult search(const NormalisedQuery& query);

 private:
  struct Ranked {
    std::uint32_t entry;  // large-database entry
    float chamfer_px;
    float score;  // c_i + α · RMS depth difference
  };
  std::vector<Ranked> rerank(const std::vector<Neighbour>& neighbours, std::span<const std::uint16_t> edge_pixels, const DistanceImage& distance) const;
  double temporal_weight(const Eigen::Ref<const Eigen::VectorXf>& q) const;
  void remember(const Eigen::VectorXf& pose);  // q_t becomes q_{t−1}
  const RetrievalDatabase& db_;
  const SearchIndex& index_;
  SearchSettings s_;
  DistanceTransformFunction transform_;
  std::optional<Eigen::VectorXf> previous_, before_previous_;
};

}  // namespace hf::retrieval
