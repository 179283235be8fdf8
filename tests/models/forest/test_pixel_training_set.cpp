#include "datasets/dataset_pack.hpp"

#include "models/forest/hand_parts/pixel_training_set.hpp"
#include "models/forest/hand_parts/rdf_settings.hpp"
#include "toy_hand_pack.hpp"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>

namespace hf::forest {

namespace fs = std::filesystem;

namespace {
struct ToyPack {
  fs::path path = fs::temp_directory_path() / "hf_forest_toy_stratified.h5";
  ToyPack() { testing::write_toy_hand_pack(path, 6, 11); }
  ~ToyPack() { fs::remove(path); }
};

PixelSampling stratified(int pixels_per_image) {
  RdfSettings s;
  s.pixels_per_image = pixels_per_image;
  s.class_stratified = true;
  return s.pixel_sampling();
}

// Labelled, valid pixels of each class in frame i (the classes the sampler may draw from).
std::vector<std::size_t> class_pixels(const datasets::DatasetPack& pack, std::size_t i) {
  const datasets::Frame f = pack.load(i);
  std::vector<std::size_t> n(17, 0);
  for (int y = 0; y < f.depth.height(); ++y)
    for (int x = 0; x < f.depth.width(); ++x)
      if (f.depth.valid(x, y) && f.parts->at(x, y) < 17) ++n[f.parts->at(x, y)];
  return n;
}

std::vector<std::size_t> drawn(const PixelTrainingSet& set, std::size_t i) {
  std::vector<std::size_t> n(17, 0);
  for (std::uint32_t k = set.first_sample[i]; k < set.first_sample[i + 1]; ++k) ++n[set.label[k]];
  return n;
}
}  // namespace

TEST(PixelTrainingSet, StratifiedSamplingGivesEachClassAnEqualShare) {
  const ToyPack toy;
  const datasets::DatasetPack pack(toy.path);
  // The toy rectangles have 400-1,600 pixels each: 300 = 100 per class fits every class.
  const PixelTrainingSet set = build_pixel_training_set(pack, stratified(300), 4);
  for (std::size_t i = 0; i < set.images.size(); ++i) {
    const auto n = drawn(set, i);
    for (std::uint8_t c : testing::kToyLabels) EXPECT_EQ(n[c], 100u) << "frame " << i << " class " << int(c);
    const datasets::Frame f = pack.load(i);
    for (std::uint32_t k = set.first_sample[i]; k < set.first_sample[i + 1]; ++k)
      EXPECT_EQ(set.label[k], f.parts->at(set.x_px[k], set.y_px[k]));
  }
}

TEST(PixelTrainingSet, StratifiedQuotasWaterFillWhenAClassIsSmall) {
  const ToyPack toy;
  const datasets::DatasetPack pack(toy.path);
  // 2,400 exceeds three times the smallest rectangle in most frames: a small class gives all its
  // pixels and the others share the rest equally (within one pixel), never more than they have.
  const int budget = 2400;
  const PixelTrainingSet set = build_pixel_training_set(pack, stratified(budget), 4);
  int frames_with_a_full_class = 0;
  for (std::size_t i = 0; i < set.images.size(); ++i) {
    const auto have = class_pixels(pack, i), n = drawn(set, i);
    std::size_t total_have = 0, total = 0, max_unsaturated = 0, min_unsaturated = SIZE_MAX, max_saturated = 0;
    for (std::uint8_t c : testing::kToyLabels) {
      ASSERT_LE(n[c], have[c]);
      total_have += have[c], total += n[c];
      if (n[c] < have[c])
        max_unsaturated = std::max(max_unsaturated, n[c]), min_unsaturated = std::min(min_unsaturated, n[c]);
      else
        max_saturated = std::max(max_saturated, n[c]);
    }
    EXPECT_EQ(total, std::min<std::size_t>(budget, total_have)) << "frame " << i;
    if (min_unsaturated != SIZE_MAX) {
      EXPECT_LE(max_unsaturated - min_unsaturated, 1u) << "frame " << i;
      EXPECT_LE(max_saturated, max_unsaturated) << "frame " << i;  // a class took all it has only if that was its share
      if (max_saturated > 0) ++frames_with_a_full_class;
    }
  }
  EXPECT_GT(frames_with_a_full_class, 0);  // the case the test is about occurred
}

TEST(PixelTrainingSet, StratifiedSamplingIsDeterministicAndDependsOnTheSeed) {
  const ToyPack toy;
  const datasets::DatasetPack pack(toy.path);
  const PixelTrainingSet a = build_pixel_training_set(pack, stratified(300), 4);
  const PixelTrainingSet b = build_pixel_training_set(pack, stratified(300), 4);
  const PixelTrainingSet c = build_pixel_training_set(pack, stratified(300), 5);
  EXPECT_EQ(a.x_px, b.x_px);
  EXPECT_EQ(a.y_px, b.y_px);
  EXPECT_NE(a.x_px, c.x_px);
}

TEST(RdfSettings, ClassStratifiedIsReadAndOptionalInOldFiles) {
  const fs::path p = fs::temp_directory_path() / "hf_rdf_settings_stratified.toml";
  std::ofstream(p) << "[pixels]\nclass_stratified = false\n";
  EXPECT_FALSE(load_rdf_settings(p).class_stratified);
  std::ofstream(p) << "[pixels]\nclass_stratified = true\n";
  EXPECT_TRUE(load_rdf_settings(p).class_stratified);
  EXPECT_TRUE(load_rdf_settings(p).pixel_sampling().class_stratified);
  nlohmann::json old = RdfSettings{}.to_json();
  old["pixels"].erase("class_stratified");  // written before the setting existed: uniform sampling
  EXPECT_FALSE(RdfSettings::from_json(old, "old").class_stratified);
  fs::remove(p);
}

}  // namespace hf::forest
