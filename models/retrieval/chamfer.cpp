#include "models/retrieval/chamfer.hpp"

#include <opencv2/imgproc.hpp>

namespace hf::retrieval {

DistanceImage distance_transform(const EdgeImage& edges) {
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

}  // namespace hf::retrieval
