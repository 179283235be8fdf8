#include "models/retrieval/chamfer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace hf::retrieval {

namespace {
constexpr int kFar = 4 * kTinyPixels;  // farther than any pixel of the image (squared px)

// The transform's first pass: g(x, y)² = squared vertical distance from (x, y) to the nearest edge
// pixel of column x (kFar if the column has none); false when the image has no edge pixel.
bool column_distances(const EdgeImage& edges, std::array<int, kTinyPixels>& g2) {
  constexpr int n = kTinySide;
  bool any = false;
  for (int x = 0; x < n; ++x) {
    int last = -1;  // row of the last edge pixel seen, downwards
    for (int y = 0; y < n; ++y) {
      if (edges[y * n + x]) last = y, any = true;
      g2[y * n + x] = last < 0 ? kFar : (y - last);
    }
    last = -1;
    for (int y = n - 1; y >= 0; --y) {
      if (edges[y * n + x]) last = y;
      int d = g2[y * n + x];
      if (last >= 0) d = std::min(d, last - y);
      g2[y * n + x] = d == kFar ? kFar : d * d;
    }
  }
  return any;
}
}  // namespace

DistanceImage distance_transform(const EdgeImage& edges) {
  constexpr int n = kTinySide;
  std::array<int, kTinyPixels> g2;
  const bool any = column_distances(edges, g2);
  DistanceImage out;
  if (!any) {
    out.fill(kNoEdgeDistancePx);
    return out;
  }
  // Rows: the lower envelope of the parabolas f(q) + (x − q)² over the columns q with an edge pixel
  // somewhere (f(q) < kFar; every row has one, since some column holds an edge).
  std::array<int, n> v;         // the envelope's parabolas, by their column
  std::array<double, n + 1> z;  // the boundaries between them
  for (int y = 0; y < n; ++y) {
    const int* f = g2.data() + y * n;
    int k = -1;
    for (int q = 0; q < n; ++q) {
      if (f[q] >= kFar) continue;
      double s = 0;
      while (k >= 0) {
        s = static_cast<double>((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * (q - v[k]));
        if (s > z[k]) break;
        --k;
      }
      ++k;
      v[k] = q;
      z[k] = k == 0 ? -1e300 : s;
      z[k + 1] = 1e300;
    }
    int j = 0;
    for (int x = 0; x < n; ++x) {
      while (z[j + 1] < x) ++j;
      const int d = x - v[j];
      out[y * n + x] = std::sqrt(static_cast<float>(d * d + f[v[j]]));
    }
  }
  return out;
}

DistanceImage distance_transform_opencv(const EdgeImage& edges) {
  DistanceImage d;
  bool any = false;
  // distanceTransform measures to the nearest zero pixel: edges become 0, the rest 1.
  cv::Mat src(kTinySide, kTinySide, CV_8U);
  for (int k = 0; k < kTinyPixels; ++k) {
    src.data[k] = edges[k] ? 0 : 1;
    any = any || edges[k];
  }
  if (!any) {
    d.fill(kNoEdgeDistancePx);
    return d;
  }
  cv::Mat dist(kTinySide, kTinySide, CV_32F, d.data());
  cv::distanceTransform(src, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  if (dist.data != reinterpret_cast<uchar*>(d.data())) std::copy_n(dist.ptr<float>(), kTinyPixels, d.begin());
  return d;
}

float directed_chamfer(const EdgeImage& from, const DistanceImage& to_distance) {
  double sum = 0;
  int n = 0;
  for (int k = 0; k < kTinyPixels; ++k)
    if (from[k]) sum += to_distance[k], ++n;
  return n ? static_cast<float>(sum / n) : kNoEdgeDistancePx;
}

float chamfer_distance(const EdgeImage& a, const DistanceImage& a_distance, const EdgeImage& b, const DistanceImage& b_distance) {
  return 0.5f * (directed_chamfer(a, b_distance) + directed_chamfer(b, a_distance));
}

std::vector<std::uint16_t> edge_pixels(const EdgeImage& edges) {
  std::vector<std::uint16_t> p;
  for (int k = 0; k < kTinyPixels; ++k)
    if (edges[k]) p.push_back(static_cast<std::uint16_t>(k));
  return p;
}

float directed_chamfer(std::span<const std::uint16_t> from, const DistanceImage& to_distance) {
  double sum = 0;
  for (const std::uint16_t k : from) sum += to_distance[k];
  return from.empty() ? kNoEdgeDistancePx : static_cast<float>(sum / static_cast<double>(from.size()));
}

float chamfer_to_candidate(std::span<const std::uint16_t> query_pixels, const DistanceImage& query_distance, const EdgeImage& candidate) {
  constexpr int n = kTinySide;
  std::array<int, kTinyPixels> g2;
  if (!column_distances(candidate, g2)) {
    return kNoEdgeDistancePx;  // both halves: the candidate's transform is kNoEdgeDistancePx everywhere, and it has no pixel
  }
  // Candidate → query: the query's transform at the candidate's edge pixels.
  double to_query = 0;
  int candidate_count = 0;
  for (int k = 0; k < kTinyPixels; ++k)
    if (candidate[k]) to_query += query_distance[k], ++candidate_count;
  // Query → candidate: per query pixel, the nearest candidate edge by the outward column search.
  double to_candidate = 0;
  for (const std::uint16_t k : query_pixels) {
    const int x = k % n, y = k / n;
    const int* row = g2.data() + y * n;
    int best = row[x];
    for (int d = 1; d < n && d * d < best; ++d) {
      if (x - d >= 0) best = std::min(best, d * d + row[x - d]);
      if (x + d < n) best = std::min(best, d * d + row[x + d]);
    }
    to_candidate += std::sqrt(static_cast<float>(best));
  }
  const float a = query_pixels.empty() ? kNoEdgeDistancePx : static_cast<float>(to_candidate / static_cast<double>(query_pixels.size()));
  const float b = static_cast<float>(to_query / candidate_count);
  return 0.5f * (a + b);
}

}  // namespace hf::retrieval
