#include "datasets/core/error.hpp"

#include "models/forest/hand_parts/rdf_settings.hpp"

#include <fstream>
#include <gtest/gtest.h>

namespace hf::forest {

namespace fs = std::filesystem;

namespace {
fs::path write_toml(const std::string& text) {
  const fs::path p = fs::temp_directory_path() / "hf_rdf_settings.toml";
  std::ofstream(p) << text;
  return p;
}
std::string error_of(const std::string& text) {
  try {
    load_rdf_settings(write_toml(text));
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RdfSettings, TomlOverridesDefaultsAndRoundTripsThroughJson) {
  const RdfSettings s = load_rdf_settings(write_toml("seed = 9\n[forest]\ntrees = 5\nmin_gain_bits = 0.01\n"
                                                    "[pixels]\ninclude_background = true\n[feature]\noffset_radius_px_m = 45\n"));
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.trees, 5);
  EXPECT_DOUBLE_EQ(s.min_gain_bits, 0.01);
  EXPECT_DOUBLE_EQ(s.offset_radius_px_m, 45.0);
  EXPECT_EQ(s.class_count(), 18);
  EXPECT_EQ(s.max_depth, RdfSettings{}.max_depth);
  EXPECT_EQ(RdfSettings::from_json(s.to_json(), "x").to_json(), s.to_json());
}

TEST(RdfSettings, UnaryFractionIsReadCheckedAndOptionalInOldFiles) {
  const RdfSettings s = load_rdf_settings(write_toml("[feature]\nunary_fraction = 0.25\n"));
  EXPECT_DOUBLE_EQ(s.unary_fraction, 0.25);
  EXPECT_DOUBLE_EQ(RdfSettings{}.unary_fraction, 0.5);
  nlohmann::json old = RdfSettings{}.to_json();
  old["feature"].erase("unary_fraction");  // written before the setting existed: no unary features
  EXPECT_DOUBLE_EQ(RdfSettings::from_json(old, "old").unary_fraction, 0.0);
  EXPECT_NE(error_of("[feature]\nunary_fraction = 1.5\n").find("'feature.unary_fraction' must be in [0, 1]"),
            std::string::npos);
}

TEST(RdfSettings, PosteriorFilterIsReadCheckedAndOffInOldFiles) {
  const RdfSettings s = load_rdf_settings(write_toml(
      "[inference]\nposterior_filter_radius_mm = 6\nposterior_filter_depth_gate_mm = 10\n"));
  EXPECT_DOUBLE_EQ(s.posterior_filter().radius_mm, 6.0);
  EXPECT_DOUBLE_EQ(s.posterior_filter().depth_gate_mm, 10.0);
  EXPECT_EQ(RdfSettings::from_json(s.to_json(), "x").to_json(), s.to_json());
  nlohmann::json old = s.to_json();  // a model written before the setting existed
  old.erase("inference");
  const RdfSettings o = RdfSettings::from_json(old, "old");
  EXPECT_FALSE(o.posterior_filter().enabled());
  EXPECT_NE(error_of("[inference]\nposterior_filter_radius_mm = -1\n")
                .find(":2: setting 'inference.posterior_filter_radius_mm' must be in [0, 200], not -1"),
            std::string::npos);
  EXPECT_NE(error_of("[inference]\nposterior_filter_depth_gate_mm = 0\n").find(":2: setting 'inference.posterior_filter_depth_gate_mm' must be in (0, 1000], not 0"),
            std::string::npos);
}

TEST(RdfSettings, NanAndOutOfRangeNumbersNameTheLineKeyAndRange) {
  EXPECT_NE(error_of("[forest]\nbag_fraction = nan\n").find(":2: setting 'forest.bag_fraction' must be in (0, 10], not nan"),
            std::string::npos);
  EXPECT_NE(error_of("[forest]\ncandidate_features = 100000000\n")
                .find(":2: setting 'forest.candidate_features' must be in [1, 100000], not 100000000"),
            std::string::npos);
  EXPECT_NE(error_of("seed = -1\n").find(":1: setting 'seed' must be in [0, 9223372036854775807], not -1"), std::string::npos);
  // A model file's settings JSON passes the same ranges.
  nlohmann::json j = RdfSettings{}.to_json();
  j["pixels"]["pixels_per_image"] = 2'000'000;
  try {
    RdfSettings::from_json(j, "m.h5");
    FAIL() << "2000000 pixels per image were accepted";
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), "m.h5: setting 'pixels.pixels_per_image' must be in [1, 1048576]");
  }
}

TEST(RdfSettings, BadFilesNameTheLineAndKey) {
  EXPECT_NE(error_of("[forest]\n\ntress = 3\n").find(":3: setting 'forest.tress' is not a known setting"), std::string::npos)
      << error_of("[forest]\n\ntress = 3\n");
  EXPECT_NE(error_of("[forest]\ntrees = \"three\"\n").find(":2: setting 'forest.trees' must be a whole number"),
            std::string::npos);
  EXPECT_NE(error_of("[forest]\ntrees = 0\n").find("'forest.trees' must be in [1, 1000]"), std::string::npos);
  EXPECT_NE(error_of("[forest\n").find("hf_rdf_settings.toml:1:"), std::string::npos) << error_of("[forest\n");
}

}  // namespace hf::forest
