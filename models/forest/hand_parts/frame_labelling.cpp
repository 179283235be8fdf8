#include "models/forest/hand_parts/frame_labelling.hpp"

#include "datasets/core/random_stream.hpp"
#include "datasets/hand_parts.hpp"

#include <algorithm>

namespace hf::forest {

FrameLabelling label_frame(const HandPartForest& forest, const datasets::Frame& frame, const LabellingSettings& settings,
                           std::uint64_t frame_index) {
  const std::vector<std::uint8_t> mask = segmentation::hand_region(frame, settings.segmentation);
  const ProbeImage image(frame.depth, mask, static_cast<std::uint16_t>(forest.settings.background_depth_mm),
                         forest.probe_ratios_for(frame.camera));
  FrameLabelling out;
  out.width_px = frame.depth.width();
  out.class_count = forest.class_count();
  out.image = datasets::PartLabelImage{frame.depth.width(), frame.depth.height(),
                             std::vector<std::uint8_t>(frame.depth.size(), datasets::kBackgroundLabel)};
  for (std::size_t p = 0; p < mask.size(); ++p)
    if (mask[p]) out.pixel.push_back(static_cast<std::uint32_t>(p)), out.image.labels[p] = datasets::kUnlabelledLabel;
  if (settings.max_pixels > 0 && out.pixel.size() > static_cast<std::size_t>(settings.max_pixels)) {
    // Partial Fisher-Yates: the first max_pixels entries become a uniform subset; kept in image order.
    core::RandomStream rng = core::RandomStream::derive(settings.seed, 0, core::StreamPurpose::kInference, frame_index);
    for (std::size_t i = 0; i < static_cast<std::size_t>(settings.max_pixels); ++i)
      std::swap(out.pixel[i], out.pixel[i + rng.below(out.pixel.size() - i)]);
    out.pixel.resize(settings.max_pixels);
    std::sort(out.pixel.begin(), out.pixel.end());
  }
  const int C = out.class_count;
  out.posterior.resize(out.pixel.size() * C);
  std::vector<std::uint16_t> x_px(out.pixel.size()), y_px(out.pixel.size());
  for (std::size_t i = 0; i < out.pixel.size(); ++i)
    x_px[i] = static_cast<std::uint16_t>(out.pixel[i] % out.width_px), y_px[i] = static_cast<std::uint16_t>(out.pixel[i] / out.width_px);
  forest.posteriors(image, x_px.data(), y_px.data(), out.pixel.size(), out.posterior.data());
  auto argmax_rows = [&](const std::vector<float>& posterior, std::vector<std::uint8_t>& label) {
    label.resize(out.pixel.size());
    for (std::size_t i = 0; i < out.pixel.size(); ++i)
      label[i] = static_cast<std::uint8_t>(HandPartForest::argmax(posterior.data() + i * C, C));
  };
  argmax_rows(out.posterior, out.forest_label);
  // The filtered posteriors decide the labels only; `posterior` stays Eq. (4), which the per-part
  // mean shift weighs its points by (filtered, they smear parts onto the desk a resting hand lies on:
  // CVAR P5 joints 16.2 -> 24.0 mm, while on synthetic frames they gained 0.1 mm).
  if (settings.filter.enabled()) {
    std::vector<float> filtered = out.posterior;
    filter_posteriors(settings.filter, frame.depth.depth_mm(), frame.depth.width(), frame.depth.height(),
                      frame.camera.fx_px, out.pixel, C, filtered);
    argmax_rows(filtered, out.label);
  } else {
    out.label = out.forest_label;
  }
  for (std::size_t i = 0; i < out.pixel.size(); ++i) out.image.labels[out.pixel[i]] = out.label[i];
  return out;
}

}  // namespace hf::forest
