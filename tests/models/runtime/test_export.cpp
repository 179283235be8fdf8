// The exporter: same model, same bytes; it refuses to overwrite the model; the file records the
// provenance of the export and of the model, and the training camera when the model has one.
#include "datasets/core/error.hpp"
#include "hand_built_forest.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/runtime/export/hand_part_forest_export.hpp"
#include "models/runtime/export/model_file_camera.hpp"
#include "models/runtime/handforge_runtime.hpp"
#include "toy_runtime_model.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <iterator>

namespace hf::runtime {

namespace fs = std::filesystem;

namespace {
std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct ExportedToyModel : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / "hf_runtime_export";
  void TearDown() override { fs::remove_all(dir); }
};
}  // namespace

TEST(RuntimeExport, SameForestSameBytes) {
  EXPECT_EQ(testing::hand_built_runtime_bytes(), testing::hand_built_runtime_bytes());
}

TEST(RuntimeExport, IdenticalLeafRowsShareOneSpanOfEntries) {
  const std::string b = testing::hand_built_runtime_bytes();
  const hfrt::Model m = hfrt::Model::from_memory(b.data(), b.size());
  EXPECT_EQ(m.leaf_count(), 6u);
  // 6 leaves of 3 distinct rows with 1 + 2 + 1 entries: 8 + 6 * 8 + 4 * 5 bytes of leaf section.
  std::uint64_t size = 0;
  for (int i = 7; i >= 0; --i) size = size << 8 | static_cast<unsigned char>(b[hfrt::kHeaderBytes + 2 * 24 + 16 + i]);
  EXPECT_EQ(size, 8u + 6 * 8 + 4 * 5);
}

TEST_F(ExportedToyModel, ExportingTwiceGivesTheSameBytesAndRecordsTheProvenance) {
  const testing::ToyRuntimeModel m = testing::write_toy_runtime_model(dir);
  core::Provenance p;
  p.tool = "hf-export";
  const fs::path again = dir / "again.hfrt";
  export_hand_part_forest(m.model, again, {}, p);
  EXPECT_EQ(read_bytes(again), read_bytes(m.runtime));
  const hfrt::Model r = hfrt::Model::from_file(m.runtime.string());
  const nlohmann::json prov = nlohmann::json::parse(r.provenance_json());
  EXPECT_EQ(prov.at("export").at("tool"), "hf-export");
  EXPECT_EQ(prov.at("model").at("kind"), "hand-part-rdf");
  EXPECT_EQ(prov.at("model").at("provenance").at("tool"), "toy_runtime_model");
  EXPECT_EQ(prov.at("model").at("format_version"), model_format_version(m.model));
  EXPECT_EQ(prov.at("labelling").at("mean_shift").at("bandwidth_mm"), 20.0);
  const auto camera = model_training_camera(m.model);
  EXPECT_EQ(r.training_camera().present, camera.has_value());
  EXPECT_EQ(prov.at("training_camera").is_null(), !camera.has_value());
  const forest::HandPartForest f = forest::load_hand_part_forest(m.model);
  EXPECT_EQ(r.tree_count(), f.trees.size());
  EXPECT_EQ(r.leaf_count(), f.leaf_count());
}

TEST_F(ExportedToyModel, RefusesToWriteOverTheModelFile) {
  const testing::ToyRuntimeModel m = testing::write_toy_runtime_model(dir);
  const std::string before = read_bytes(m.model);
  core::Provenance p;
  EXPECT_THROW(export_hand_part_forest(m.model, m.model, {}, p), core::Error);
  EXPECT_THROW(export_hand_part_forest(m.model, dir / "." / m.model.filename(), {}, p), core::Error);
  EXPECT_EQ(read_bytes(m.model), before);
}

TEST(RuntimeExport, TheFuzzSeedIsTheHandBuiltExportOfThisFormat) {
  // The loader's fuzz target starts from this file; a format change must regenerate it:
  // build/bin/hfrt_write_toy_files DIR, then copy DIR/hand_built.hfrt into the corpus folder.
  EXPECT_EQ(read_bytes(fs::path(HF_RUNTIME_SEED_CORPUS) / "hand_built.hfrt"), testing::hand_built_runtime_bytes());
}

}  // namespace hf::runtime
