#include "toy_runtime_model.hpp"

#include "datasets/dataset_pack.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/forest/hand_parts/hand_part_forest_trainer.hpp"
#include "models/runtime/export/hand_part_forest_export.hpp"
#include "../forest/toy_hand_pack.hpp"

namespace hf::runtime::testing {

ToyRuntimeModel write_toy_runtime_model(const std::filesystem::path& dir, const ForestExportSettings& settings) {
  std::filesystem::create_directories(dir);
  ToyRuntimeModel m{dir / "toy_test_pack.h5", dir / "toy_rdf.h5", dir / "toy_rdf.hfrt"};
  const std::filesystem::path train = dir / "toy_train_pack.h5";
  forest::testing::write_toy_hand_pack(train, 12, 1);
  forest::testing::write_toy_hand_pack(m.pack, 4, 2);
  forest::RdfSettings s;
  s.trees = 2, s.max_depth = 12, s.candidate_features = 100, s.pixels_per_image = 300, s.offset_radius_px_m = 8, s.seed = 5;
  const datasets::DatasetPack pack(train);
  forest::HandPartForest forest = forest::train_hand_part_forest(forest::build_pixel_training_set(pack, s.pixel_sampling(), s.seed), s);
  forest.provenance.tool = "toy_runtime_model";
  forest::save_hand_part_forest(m.model, forest);
  std::filesystem::remove(train);
  core::Provenance p;
  p.tool = "hf-export";
  export_hand_part_forest(m.model, m.runtime, settings, p);
  return m;
}

}  // namespace hf::runtime::testing
