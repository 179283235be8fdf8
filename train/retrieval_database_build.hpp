#pragma once
// Building the retrieval databases (thesis §4.1, Fig. 4.2, on depth), in order:
//   1. render   N poses of the synthetic-frame generator (labeling/synthetic_frames.hpp, the sampler
//               of `hf-label synth`'s configuration, no sensor noise, no scene, independent poses
//               even when the configuration asks for sequences), entry i from the
//               frame stream of (seed, i), in parallel; each normalised like a query (all valid
//               pixels are the hand) into its tiny image and edges, its joints relative to ρ0;
//               an entry whose hand leaves the image is left out;
//   2. select   the small database by farthest-point sampling on the joint-angle RMS distance;
//   3. realise  (with real packs) every real frame that has ground-truth joints and an IK-fitted
//               /pose (`hf-label relabel`): its hand segmented by the database's own strategy (no
//               ground truth), normalised like a query; appended to the large database (its 26-DoF
//               pose from the IK fit, its annotated joints relative to its ρ0, its edges) and to the
//               small one with its real tiny image (thesis §4.1: the small database of real images
//               of the user's hand; every real frame kept, in pack order, after the rendered ones);
//   4. reduce   the image PCA over the small entries' tiny images (real ones among them), the pose
//               PCA over the large entries' relative joints (each fitted on at most pca_rows evenly
//               spaced rows).
// Every entry depends on its index alone and every reduction runs in a fixed order, so the same
// seed gives the same database bytes on any thread count.
#include "labeling/synthetic_frames.hpp"
#include "models/retrieval/retrieval_database.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::train {

struct RetrievalBuildSettings {
  labeling::SynthSettings synth;   // camera, seed, sampler; frames = entries, noise, scene and sequences off
  std::size_t entries = 100'000;   // large database
  std::size_t small_entries = 5000;
  int image_dimension = 32;        // image PCA components (the kd-tree's dimension)
  int pose_dimension = 8;          // pose PCA components (clustering, large-database sampling)
  std::size_t pca_rows = 1500;     // rows each PCA is fitted on
  retrieval::TinyImageSettings tiny;
  segmentation::HandRegionSettings segmentation;  // how queries find their hand (recorded in the file)
  std::vector<std::filesystem::path> real_packs;  // packs of real frames for the small database (none: all rendered)

  nlohmann::json to_json() const;
  // Throws hf::core::Error naming the setting for a value out of range.
  void validate() const;
};

struct RetrievalBuildSummary {
  std::size_t rendered = 0, kept = 0, small = 0;
  std::size_t real_frames = 0, real_kept = 0;  // frames of the real packs, and those realised (a hand found, every joint labelled)
  double render_seconds = 0, select_seconds = 0, real_seconds = 0, pca_seconds = 0;
  nlohmann::json to_json() const;
};

// The databases of `settings`; `tool` names the provenance's tool.
retrieval::RetrievalDatabase build_retrieval_database(const RetrievalBuildSettings& settings, const std::string& tool,
                                                      RetrievalBuildSummary* summary = nullptr);

}  // namespace hf::train
