#include "models/forest/hand_parts/hand_part_training_context.hpp"

namespace hf::forest {

HandPartTrainingContext::HandPartTrainingContext(const PixelTrainingSet& set, int class_count,
                                                 double offset_radius_px_m, std::vector<double> class_weights,
                                                 double unary_fraction)
    : set_(set),
      radius_px_m_(offset_radius_px_m),
      unary_fraction_(unary_fraction),
      weights_(std::move(class_weights)),
      entropy_(class_count, weights_) {
  offset_scale_.resize(set.sample_count());
  depth_mm_.resize(set.sample_count());
  for (std::size_t s = 0; s < set.sample_count(); ++s) {
    const ProbeImage& image = set.images[set.image_of[s]];
    depth_mm_[s] = image.at(set.x_px[s], set.y_px[s]);
    // Per frame: each image's own ratios against the training camera (pixel_training_set.hpp).
    offset_scale_[s] = probe_scale(static_cast<float>(depth_mm_[s]), image.ratios());
  }
}

std::vector<double> inverse_frequency_weights(const std::vector<std::uint64_t>& class_counts) {
  std::vector<double> w(class_counts.size(), 0.0);
  int present = 0;
  double sum = 0;
  for (std::size_t c = 0; c < w.size(); ++c)
    if (class_counts[c] > 0) w[c] = 1.0 / static_cast<double>(class_counts[c]), sum += w[c], ++present;
  for (double& x : w) x *= present / sum;
  return w;
}

}  // namespace hf::forest
