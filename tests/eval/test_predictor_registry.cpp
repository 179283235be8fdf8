// The registry picks a model family by the kind its model file states, and refuses files it cannot
// run with one line naming the file.
#include "eval/predict/predictor_registry.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/model_file.hpp"
#include "predict_fixtures.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>

namespace hf::eval {
namespace {

namespace fs = std::filesystem;

std::string family_error(const fs::path& p) {
  try {
    predict::predictor_family_for_model(p);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

// The family's predictor after parsing `flags` as hf-predict would.
std::unique_ptr<predict::Predictor> make(const predict::PredictorFamily& family, const fs::path& model, const std::string& flags = "") {
  CLI::App app;
  const std::unique_ptr<predict::PredictorFactory> factory = family.make_factory();
  factory->add_flags(app);
  app.parse(flags, false);
  return factory->create(model);
}

TEST(PredictorRegistry, PicksThePredictorByTheModelFilesKind) {
  const fs::path forest = fs::temp_directory_path() / "forest.h5", svr = fs::temp_directory_path() / "svr.h5";
  testing::write_toy_forest(forest);
  testing::write_toy_blob_classifier(svr);

  const predict::PredictorFamily& f = predict::predictor_family_for_model(forest);
  EXPECT_EQ(f.kind, "hand-part-rdf");
  const std::unique_ptr<predict::Predictor> rdf = make(f, forest);
  EXPECT_EQ(rdf->method(), "hand-part-rdf");
  EXPECT_EQ(rdf->part_class_count(), 17);
  EXPECT_FALSE(rdf->stateful());
  EXPECT_EQ(rdf->config()["model"], forest.string());
  EXPECT_EQ(rdf->config()["posterior_filter"]["radius_mm"], 10.0);  // the model's inference setting

  const predict::PredictorFamily& s = predict::predictor_family_for_model(svr);
  EXPECT_EQ(s.kind, "fingertip-blob-svr");
  const std::unique_ptr<predict::Predictor> tips = make(s, svr);
  EXPECT_EQ(tips->method(), "ar-glasses-fingertips");
  EXPECT_EQ(tips->config()["classifier_model"], svr.string());
  EXPECT_TRUE(tips->fingertips_unordered());
  EXPECT_EQ(tips->part_class_count(), 0);
}

TEST(PredictorRegistry, FamiliesAreListedByKind) {
  std::vector<std::string> kinds;
  for (const predict::PredictorFamily& f : predict::predictor_families()) kinds.push_back(f.kind);
  EXPECT_EQ(kinds, (std::vector<std::string>{"cdo-tracker", "fingertip-blob-svr", "hand-part-rdf", "holistic-rf", "hso", "lrf", "patch-rf", "rer", "retrieval-db"}));
  EXPECT_THROW(predict::register_predictor_family({"hand-part-rdf", "", "again", nullptr}), core::Error);
}

TEST(PredictorRegistry, UnknownKindNamesTheFileItsKindAndTheKnownKinds) {
  const fs::path p = fs::temp_directory_path() / "banana.h5";
  {
    core::h5::AtomicFile file(p);
    H5::Group root = file.file().openGroup("/");
    models::write_model_header(root, models::ModelFileHeader{"banana-net", 1, core::Provenance{"test"}, {}});
    file.commit();
  }
  EXPECT_EQ(family_error(p),
            p.string() + ": no predictor for model kind 'banana-net' (known kinds: cdo-tracker, fingertip-blob-svr, hand-part-rdf, holistic-rf, hso, lrf, patch-rf, rer, retrieval-db)");
}

TEST(PredictorRegistry, NonModelFilesAreClearErrors) {
  const fs::path pack = fs::temp_directory_path() / "pack.h5", text = fs::temp_directory_path() / "model.txt";
  testing::write_sequence_pack(pack, {"a"});
  std::ofstream(text) << "not a model\n";
  EXPECT_EQ(family_error(pack), pack.string() + ": not a handforge model file (attribute 'magic' is not 'handforge-model')");
  EXPECT_EQ(family_error(text), text.string() + ": not an HDF5 file");
  EXPECT_EQ(family_error(fs::temp_directory_path() / "absent.h5"), (fs::temp_directory_path() / "absent.h5").string() + ": no such file");
}

TEST(PredictorRegistry, FingertipsRunUntrainedTheForestNeedsItsModel) {
  EXPECT_EQ(predict::untrained_methods(), std::vector<std::string>{"fingertips"});
  const predict::PredictorFamily& tips = predict::predictor_family_for_method("fingertips");
  EXPECT_EQ(tips.kind, "fingertip-blob-svr");
  const std::unique_ptr<predict::Predictor> p = make(tips, "");
  EXPECT_EQ(p->config()["classifier_model"], "");
  EXPECT_TRUE(p->stateful());
  EXPECT_FALSE(make(tips, "", "--no-tracking")->stateful());
  EXPECT_THROW(predict::predictor_family_for_method("rdf"), core::Error);
  EXPECT_THROW(make(predict::predictor_family_for_method("fingertips"), "", "--settings /no/such.toml"), CLI::ValidationError);
  const std::vector<predict::PredictorFamily>& all = predict::predictor_families();
  const auto forest = std::find_if(all.begin(), all.end(), [](const predict::PredictorFamily& f) { return f.kind == "hand-part-rdf"; });
  ASSERT_NE(forest, all.end());
  EXPECT_TRUE(forest->untrained_method.empty());
  EXPECT_THROW(make(*forest, ""), core::Error);
}

TEST(PredictorRegistry, ForestFlagsOutsideTheirRangesAreRefused) {
  const fs::path forest = fs::temp_directory_path() / "forest.h5";
  testing::write_toy_forest(forest);
  const predict::PredictorFamily& f = predict::predictor_family_for_model(forest);
  for (const char* bad : {"--filter-radius-mm 300", "--filter-depth-gate-mm 0", "--bandwidth-mm=-1", "--min-probability 2",
                          "--max-pixels=-5", "--segment-radius-mm=-1", "--segmentation nearest"})
    EXPECT_THROW(make(f, forest, bad), CLI::ValidationError) << bad;
  const std::unique_ptr<predict::Predictor> p = make(f, forest, "--filter-radius-mm 0 --segment-radius-mm 150 --max-pixels 100 --seed 5");
  EXPECT_EQ(p->config()["posterior_filter"]["radius_mm"], 0.0);
  EXPECT_EQ(p->config()["segmentation"], (nlohmann::json{{"strategy", "joint-radius"}, {"radius_mm", 150.0}}));
  // Without ground truth: the nearest surface, at the default radius unless one is given.
  EXPECT_EQ(make(f, forest, "--segmentation nearest-component")->config()["segmentation"]["radius_mm"], 250.0);
  EXPECT_EQ(make(f, forest, "--segmentation bottom-edge --segment-radius-mm 180")->config()["segmentation"]["strategy"], "bottom-edge");
  EXPECT_EQ(p->config()["max_pixels"], 100);
  EXPECT_EQ(p->seed(), 5u);
}

}  // namespace
}  // namespace hf::eval
