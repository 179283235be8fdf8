// hf-train's built-in defaults are the shipped train/configs/rdf_default.toml, not a second set of
// numbers: the compiled-in text is the file's, and parsing it gives the settings the file gives.
#include "datasets/core/error.hpp"
#include "models/forest/hand_parts/rdf_settings.hpp"
#include "train/shipped_configs.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace hf::train {
namespace {

TEST(ShippedConfigs, BuiltInRdfDefaultsAreTheShippedFile) {
  const std::string path = std::string(HF_SOURCE_DIR) + "/train/configs/rdf_default.toml";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(std::string(shipped_rdf_default_toml()), text.str()) << "rebuild: the compiled-in copy is stale";
  const forest::RdfSettings built_in = forest::parse_rdf_settings(shipped_rdf_default_toml(), kShippedRdfDefaultName);
  EXPECT_EQ(built_in.to_json(), forest::load_rdf_settings(path).to_json());
  // The figures the README quotes are of these settings (16 trees x 100 candidates, 62 class-stratified
  // pixels, the 6 mm / 8 mm posterior filter), not of the library's engine defaults.
  EXPECT_EQ(built_in.trees, 16);
  EXPECT_EQ(built_in.candidate_features, 100);
  EXPECT_EQ(built_in.pixels_per_image, 62);
  EXPECT_TRUE(built_in.class_stratified);
  EXPECT_DOUBLE_EQ(built_in.posterior_filter_radius_mm, 6.0);
}

TEST(ShippedConfigs, TextSettingsErrorsNameTheSource) {
  try {
    forest::parse_rdf_settings("[forest]\ntrees = 0\n", "built-in");
    FAIL() << "trees = 0 accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("built-in"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("forest.trees"), std::string::npos) << e.what();
  }
  EXPECT_THROW(forest::parse_rdf_settings("[forest\n", "built-in"), core::Error);
}

}  // namespace
}  // namespace hf::train
