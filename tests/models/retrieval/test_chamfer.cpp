// Chamfer distance: the distance-transform version equals a brute-force nearest-edge search on
// small images, is symmetric and zero for identical images; an image without edges is far from all.
#include "models/retrieval/chamfer.hpp"

#include "datasets/core/random_stream.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

namespace hf::retrieval {
namespace {

EdgeImage random_edges(std::uint64_t seed, double density) {
  core::FrameRandomStream rng(seed, 7);
  EdgeImage e{};
  for (auto& v : e) v = rng.bernoulli(density) ? 1 : 0;
  return e;
}

// Mean over the edge pixels of `from` of the distance to the nearest edge pixel of `to`, by brute force.
double brute_directed(const EdgeImage& from, const EdgeImage& to) {
  double sum = 0;
  int n = 0;
  for (int a = 0; a < kTinyPixels; ++a) {
    if (!from[a]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int b = 0; b < kTinyPixels; ++b)
      if (to[b]) best = std::min(best, std::hypot(a % kTinySide - b % kTinySide, a / kTinySide - b / kTinySide));
    sum += best, ++n;
  }
  return sum / n;
}

TEST(Chamfer, EqualsBruteForceReference) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const EdgeImage a = random_edges(seed, 0.01 * static_cast<double>(seed)), b = random_edges(seed + 100, 0.02);
    const float c = chamfer_distance(a, distance_transform(a), b, distance_transform(b));
    const double reference = 0.5 * (brute_directed(a, b) + brute_directed(b, a));
    EXPECT_NEAR(c, reference, 1e-3 * reference + 1e-4) << "seed " << seed;
  }
}

// Ours (the lower envelope of parabolas) and OpenCV's precise transform are both exact: the same
// values on sparse, dense, border-only and single-pixel images.
TEST(Chamfer, EnvelopeTransformEqualsOpenCv) {
  std::vector<EdgeImage> images;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) images.push_back(random_edges(seed, 0.002 * static_cast<double>(seed * seed)));
  EdgeImage corner{}, border{};
  corner[kTinyPixels - 1] = 1;
  for (int k = 0; k < kTinySide; ++k) border[k] = 1;  // the top row only: columns without other edges
  images.push_back(corner), images.push_back(border);
  for (std::size_t m = 0; m < images.size(); ++m) {
    const DistanceImage ours = distance_transform(images[m]), reference = distance_transform_opencv(images[m]);
    for (int k = 0; k < kTinyPixels; ++k) ASSERT_NEAR(ours[k], reference[k], 1e-4f) << "image " << m << " pixel " << k;
  }
}

// The refinement's chamfer without the candidate's transform, and the sums over edge-pixel lists,
// give exactly the values of the full-transform chamfer (the same float sums in the same order).
TEST(Chamfer, CandidateWithoutItsTransformEqualsFullChamfer) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const EdgeImage q = random_edges(seed, 0.03), c = random_edges(seed + 50, 0.004 * static_cast<double>(seed));
    const DistanceImage dq = distance_transform(q), dc = distance_transform(c);
    const std::vector<std::uint16_t> qp = edge_pixels(q);
    EXPECT_EQ(chamfer_to_candidate(qp, dq, c), chamfer_distance(q, dq, c, dc)) << "seed " << seed;
    EXPECT_EQ(directed_chamfer(qp, dc), directed_chamfer(q, dc)) << "seed " << seed;
  }
  const EdgeImage none{}, a = random_edges(2, 0.02);
  EXPECT_EQ(chamfer_to_candidate(edge_pixels(a), distance_transform(a), none), kNoEdgeDistancePx);
  EXPECT_EQ(chamfer_to_candidate({}, distance_transform(none), a), chamfer_distance(none, distance_transform(none), a, distance_transform(a)));
}

TEST(Chamfer, DistanceTransformIsExactEuclidean) {
  EdgeImage e{};
  e[10 * kTinySide + 10] = 1;
  const DistanceImage d = distance_transform(e);
  EXPECT_FLOAT_EQ(d[10 * kTinySide + 10], 0.0f);
  EXPECT_NEAR(d[13 * kTinySide + 14], 5.0f, 1e-4);  // a 3-4-5 triangle
  EXPECT_NEAR(d[63 * kTinySide + 63], std::hypot(53.0, 53.0), 1e-3);
}

TEST(Chamfer, SymmetricAndZeroOnItself) {
  const EdgeImage a = random_edges(9, 0.03), b = random_edges(10, 0.05);
  const DistanceImage da = distance_transform(a), db = distance_transform(b);
  EXPECT_FLOAT_EQ(chamfer_distance(a, da, a, da), 0.0f);
  EXPECT_FLOAT_EQ(chamfer_distance(a, da, b, db), chamfer_distance(b, db, a, da));
  EXPECT_GT(chamfer_distance(a, da, b, db), 0.0f);
}

TEST(Chamfer, NoEdgesIsFarFromEverything) {
  const EdgeImage none{}, a = random_edges(3, 0.02);
  const DistanceImage dn = distance_transform(none);
  EXPECT_FLOAT_EQ(dn[0], kNoEdgeDistancePx);
  EXPECT_FLOAT_EQ(directed_chamfer(none, distance_transform(a)), kNoEdgeDistancePx);
  EXPECT_GE(chamfer_distance(a, distance_transform(a), none, dn), kNoEdgeDistancePx / 2);
}

TEST(Chamfer, PackedEdgesRoundTrip) {
  const EdgeImage a = random_edges(5, 0.3);
  std::uint8_t packed[kPackedEdgeBytes];
  pack_edges(a, packed);
  EXPECT_EQ(unpack_edges(packed), a);
}

}  // namespace
}  // namespace hf::retrieval
