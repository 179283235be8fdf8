// Chamfer distance: the distance-transform version equals a brute-force nearest-edge search on
// small images, is symmetric and zero for identical images; an image without edges is far from all.
#include "models/retrieval/chamfer.hpp"

#include "datasets/core/random_stream.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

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
