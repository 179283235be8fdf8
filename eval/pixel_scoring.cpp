#include "eval/pixel_scoring.hpp"

#include <vector>

namespace hf::eval {

ConfusionMatrix score_pixel_samples(const forest::HandPartForest& forest, const forest::PixelTrainingSet& set) {
  const int C = forest.class_count();
  ConfusionMatrix m(C);
  std::vector<float> p(C);
  for (std::size_t k = 0; k < set.sample_count(); ++k) {
    forest.posterior(set.images[set.image_of[k]], set.x_px[k], set.y_px[k], p.data());
    m.add(set.label[k], forest::HandPartForest::argmax(p.data(), C));
  }
  return m;
}

}  // namespace hf::eval
