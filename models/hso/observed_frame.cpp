#include "models/hso/observed_frame.hpp"

#include "datasets/core/error.hpp"
#include "models/hso/hso_model.hpp"
#include "models/segmentation/hand_region.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace hf::hso {

ObservedFrame observe_frame(const datasets::Frame& frame, std::vector<std::uint8_t> silhouette, std::uint16_t background_depth_mm,
                            forest::ProbeRatios ratios) {
  ObservedFrame o;
  o.camera = frame.camera;
  o.width_px = frame.depth.width(), o.height_px = frame.depth.height();
  const std::size_t n = static_cast<std::size_t>(o.width_px) * o.height_px;
  if (silhouette.size() != n) throw core::Error("HSO: the silhouette is not the depth image's size");
  o.ratios = ratios;
  o.hand_depth_mm.assign(n, 0.f);
  o.box_u0 = o.width_px, o.box_v0 = o.height_px;
  for (int v = 0; v < o.height_px; ++v)
    for (int u = 0; u < o.width_px; ++u) {
      std::uint8_t& s = silhouette[o.index(u, v)];
      s = s && frame.depth.valid(u, v);
      if (!s) continue;
      o.hand_depth_mm[o.index(u, v)] = frame.depth.depth_mm(u, v);
      o.box_u0 = std::min(o.box_u0, u), o.box_v0 = std::min(o.box_v0, v);
      o.box_u1 = std::max(o.box_u1, u + 1), o.box_v1 = std::max(o.box_v1, v + 1);
    }
  o.centroid = pose_regression::hand_centroid(frame, silhouette);
  o.distance_px.assign(n, 1e6f);
  if (o.centroid.valid) {
    // distanceTransform measures to the nearest zero pixel: zero on the silhouette.
    cv::Mat off(o.height_px, o.width_px, CV_8U);
    for (std::size_t i = 0; i < n; ++i) off.data[i] = silhouette[i] ? 0 : 255;
    cv::Mat dist(o.height_px, o.width_px, CV_32F, o.distance_px.data());
    cv::distanceTransform(off, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    o.probes = forest::ProbeImage(frame.depth, silhouette, background_depth_mm, ratios);
  }
  o.silhouette = std::move(silhouette);
  return o;
}

ObservedFrame observe_frame(const HsoModel& model, const datasets::Frame& frame) {
  return observe_frame(frame, segmentation::hand_region(frame, model.settings.hand_region()),
                       static_cast<std::uint16_t>(model.settings.background_depth_mm), model.probe_ratios_for(frame.camera));
}

}  // namespace hf::hso
