#include "models/retrieval/retrieval_database.hpp"

#include "datasets/core/error.hpp"
#include "models/hand/hand_pose.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::retrieval {

namespace {
constexpr float kMaxJointOffsetMm = 1000;  // no joint lies a metre from its hand's centroid

void check_pca(const Pca& p, int input, const char* name, const std::string& where) {
  if (p.input_dimension() != input || p.axes.rows() != input || p.dimension() < 1 || p.variance.size() != p.dimension())
    throw core::Error(fmt::format("{}: {} PCA is {} → {} where {} inputs were expected", where, name, p.axes.rows(), p.dimension(), input));
  if (!p.mean.allFinite() || !p.axes.allFinite() || !p.variance.allFinite() || (p.variance.array() < 0).any())
    throw core::Error(fmt::format("{}: {} PCA holds a non-finite or negative value", where, name));
}
}  // namespace

void RetrievalDatabase::check(const std::string& where) const {
  if (joint_count < 1 || joint_count > 64) throw core::Error(fmt::format("{}: joint_count {} out of [1, 64]", where, joint_count));
  const std::size_t n = size();
  if (n < 1) throw core::Error(fmt::format("{}: the large database is empty", where));
  if (joints_mm.size() != n * 3 * joint_count || poses.size() != n * hand::kPoseDofs || edges.size() != n * kPackedEdgeBytes)
    throw core::Error(fmt::format("{}: the large database's poses, joints and edges hold different entry counts", where));
  for (std::size_t k = 0; k < joints_mm.size(); ++k)
    if (!std::isfinite(joints_mm[k]) || std::fabs(joints_mm[k]) > kMaxJointOffsetMm)
      throw core::Error(fmt::format("{}: joint offset {} of entry {} is {} (finite, |value| <= {} mm)", where, k % (3 * joint_count),
                                    k / (3 * joint_count), joints_mm[k], kMaxJointOffsetMm));
  for (std::size_t k = 0; k < poses.size(); ++k)
    if (!std::isfinite(poses[k]) || std::fabs(poses[k]) > 1e5f)
      throw core::Error(fmt::format("{}: pose value {} of entry {} is {}", where, k % hand::kPoseDofs, k / hand::kPoseDofs, poses[k]));
  if (small_entries.empty()) throw core::Error(fmt::format("{}: the small database is empty", where));
  if (small_tiny.size() != small_entries.size() * kTinyPixels)
    throw core::Error(fmt::format("{}: the small database holds {} entries but {} tiny images", where, small_entries.size(),
                                  small_tiny.size() / kTinyPixels));
  for (std::size_t s = 0; s < small_entries.size(); ++s)
    if (small_entries[s] >= n)
      throw core::Error(fmt::format("{}: small entry {} names large entry {} of {}", where, s, small_entries[s], n));
  check_pca(image_pca, kTinyPixels, "the image", where);
  check_pca(pose_pca, 3 * joint_count, "the pose", where);
  if (!(tiny.box_mm >= 50 && tiny.box_mm <= 1000) || !(tiny.edge_step_mm > 0 && tiny.edge_step_mm <= 500) || tiny.min_hand_px < 1)
    throw core::Error(fmt::format("{}: tiny-image settings out of range (box_mm {}, edge_step_mm {}, min_hand_px {})", where, tiny.box_mm,
                                  tiny.edge_step_mm, tiny.min_hand_px));
  segmentation.check(where);
}

Eigen::VectorXf tiny_vector(const std::uint8_t* tiny) {
  Eigen::VectorXf v(kTinyPixels);
  for (int k = 0; k < kTinyPixels; ++k) v(k) = tiny[k];
  return v;
}

SearchIndex build_search_index(const RetrievalDatabase& db) {
  SearchIndex x;
  const auto S = static_cast<Eigen::Index>(db.small_size());
  x.small_coordinates.resize(S, db.image_pca.dimension());
#pragma omp parallel for schedule(static) if (S > 256)
  for (Eigen::Index s = 0; s < S; ++s) x.small_coordinates.row(s) = db.image_pca.project(tiny_vector(db.tiny_of_small(s))).transpose();
  const auto N = static_cast<Eigen::Index>(db.size());
  x.pose_coordinates.resize(N, db.pose_pca.dimension());
#pragma omp parallel for schedule(static) if (N > 4096)
  for (Eigen::Index i = 0; i < N; ++i) x.pose_coordinates.row(i) = db.pose_pca.project(db.joints_of(i)).transpose();
  x.small_edge_pixels.resize(static_cast<std::size_t>(S));
  x.small_distances.resize(static_cast<std::size_t>(S));
#pragma omp parallel for schedule(static) if (S > 256)
  for (Eigen::Index s = 0; s < S; ++s) {
    const EdgeImage e = db.edges_of(db.small_entries[s]);
    x.small_edge_pixels[s] = edge_pixels(e);
    x.small_distances[s] = distance_transform(e);
  }
  x.small_tree = std::make_unique<KdTree>(x.small_coordinates);
  x.pose_tree = std::make_unique<KdTree>(x.pose_coordinates);
  return x;
}

}  // namespace hf::retrieval
