#include "predict_fixtures.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/dataset_pack.hpp"
#include "models/fingertip/blob_classifier.hpp"
#include "models/fingertip/fingertip_settings.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/forest/hand_parts/hand_part_forest_trainer.hpp"
#include "tests/models/forest/toy_hand_pack.hpp"

#include <fmt/format.h>

namespace hf::eval::testing {

void write_toy_forest(const std::filesystem::path& model) {
  const std::filesystem::path pack_path = model.string() + ".pack.h5";
  forest::testing::write_toy_hand_pack(pack_path, 6, 9);
  forest::RdfSettings s;
  s.trees = 2, s.max_depth = 8, s.candidate_features = 20, s.pixels_per_image = 200, s.offset_radius_px_m = 20;
  s.posterior_filter_radius_mm = 10;
  s.seed = 77;
  const datasets::DatasetPack pack(pack_path);
  forest::HandPartForest f = forest::train_hand_part_forest(forest::build_pixel_training_set(pack, s.pixel_sampling(), s.seed), s);
  f.provenance = core::Provenance{"test", "0.1.0", "abc", s.seed, s.to_json()};
  f.training_data = {{"frames", 6}};
  forest::save_hand_part_forest(model, f);
  std::filesystem::remove(pack_path);
}

void write_toy_blob_classifier(const std::filesystem::path& model) {
  const fingertip::ClassifierSettings defaults;
  std::vector<fingertip::LabelledFeature> samples;
  for (int i = 0; i < 20; ++i) {
    fingertip::LabelledFeature s;
    s.is_hand = i % 2 == 0;
    for (int r = 0; r < defaults.ray_count; ++r) s.feature.push_back(s.is_hand ? 0.5f + 0.01f * r : 2.0f - 0.01f * i);
    samples.push_back(std::move(s));
  }
  fingertip::BlobClassifier::train(samples, fingertip::SvrParameters{}, defaults.ray_count, defaults.ray_step_deg,
                                   core::Provenance{"test", "0.1.0", "abc", 0, {}})
      .save(model);
}

void write_sequence_pack(const std::filesystem::path& path, const std::vector<std::string>& sequences) {
  const datasets::Camera cam = datasets::icvl_camera();
  datasets::DatasetPackWriter w(path, datasets::PackHeader{cam, "icvl", {}, false, core::Provenance{"test", "0.1.0", "abc", 0, {}}});
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    datasets::Frame f;
    f.id = fmt::format("f{}", i);
    f.sequence = sequences[i];
    f.camera = cam;
    f.depth = datasets::DepthImage(cam.width_px, cam.height_px);
    f.layout = &datasets::benchmark_joints("icvl").layout;
    f.joints = datasets::JointPositions(16);
    w.append(f);
  }
  w.commit();
}

}  // namespace hf::eval::testing
