#pragma once
// The two databases of the hierarchical search (thesis §4) and what the search derives from them.
//
// Large database: N rendered entries, each its 26-DoF pose (hand::HandPose::to_vector), its joints
// relative to the rendered hand's centroid ρ0 (canonical layout, mm, the render camera's frame) and
// its edge image (64 × 64 bits). Small database: the entries chosen from the large one by
// farthest-point sampling on the joint-angle RMS distance, each with its tiny depth image. Two PCAs:
// of the small entries' tiny images (the kd-tree's space) and of the large entries' relative joints
// (the space the neighbours' poses are clustered and the large database is sampled in).
#include "datasets/camera.hpp"
#include "datasets/core/provenance.hpp"
#include "models/retrieval/chamfer.hpp"
#include "models/retrieval/kd_tree.hpp"
#include "models/retrieval/pca.hpp"
#include "models/retrieval/tiny_image.hpp"
#include "models/segmentation/hand_region.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

namespace hf::retrieval {

inline constexpr const char* kRetrievalKind = "retrieval-db";
inline constexpr int kRetrievalFormatVersion = 1;

struct RetrievalDatabase {
  core::Provenance provenance;
  nlohmann::json training_data = nlohmann::json::object();
  datasets::Camera camera;                    // the render camera
  TinyImageSettings tiny;                     // how entries and queries are normalised
  segmentation::HandRegionSettings segmentation;  // how a query's hand is found
  int joint_count = 0;                        // canonical joints per entry

  // Large database, N entries.
  std::vector<float> poses;          // N × 26
  std::vector<float> joints_mm;      // N × 3 joint_count, relative to the entry's ρ0
  std::vector<std::uint8_t> edges;   // N × kPackedEdgeBytes
  // Small database, S entries.
  std::vector<std::uint32_t> small_entries;  // S indices into the large database, in the order chosen
  std::vector<std::uint8_t> small_tiny;      // S × kTinyPixels
  Pca image_pca;                     // kTinyPixels → image dimension
  Pca pose_pca;                      // 3 joint_count → pose dimension

  std::size_t size() const { return joint_count ? joints_mm.size() / (3 * static_cast<std::size_t>(joint_count)) : 0; }
  std::size_t small_size() const { return small_entries.size(); }
  Eigen::Map<const Eigen::VectorXf> joints_of(std::size_t entry) const {
    return {joints_mm.data() + entry * 3 * joint_count, 3 * joint_count};
  }
  EdgeImage edges_of(std::size_t entry) const { return unpack_edges(edges.data() + entry * kPackedEdgeBytes); }
  const std::uint8_t* tiny_of_small(std::size_t s) const { return small_tiny.data() + s * kTinyPixels; }
  // Throws hf::core::Error naming `where` when the tables do not fit together or hold an unphysical value.
  void check(const std::string& where) const;
};

// What the search derives from a database once, at load: the small entries' image coordinates in
// their kd-tree, and the large entries' pose coordinates in theirs.
struct SearchIndex {
  Eigen::MatrixXf small_coordinates;  // S × image dimension
  Eigen::MatrixXf pose_coordinates;   // N × pose dimension
  std::unique_ptr<KdTree> small_tree, pose_tree;
  std::vector<std::vector<std::uint16_t>> small_edge_pixels;  // S, the small entries' edge pixels
  std::vector<DistanceImage> small_distances;                 // S, their distance transforms
};
SearchIndex build_search_index(const RetrievalDatabase& db);

// A tiny image as the float vector the image PCA takes.
Eigen::VectorXf tiny_vector(const std::uint8_t* tiny);

}  // namespace hf::retrieval
