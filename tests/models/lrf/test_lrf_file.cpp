// The LRF model file: a round trip keeps every table, and the reader refuses another kind, a
// non-finite offset, a broken LTM and stages that do not fit it, each with a message naming the field.
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/lrf/lrf_file.hpp"
#include "tiny_lrf.hpp"

#include <H5Cpp.h>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <limits>

namespace hf::lrf {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("lrf_file_" + name + ".h5"); }

LrfForest sample_forest() {
  LrfForest f = testing::constant_icvl_lrf(2);
  f.ltm_distance = "geodesic";
  f.ltm_fingerprint = "0123456789abcdef";
  f.provenance.tool = "test";
  return f;
}

std::string load_error(const fs::path& p) {
  try {
    load_lrf(p);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

TEST(LrfFile, RoundTripKeepsEveryTable) {
  const LrfForest f = sample_forest();
  save_lrf(temp("round"), f);
  const LrfForest g = load_lrf(temp("round"));
  EXPECT_EQ(g.trees, f.trees);
  EXPECT_EQ(g.ltm, f.ltm);
  EXPECT_EQ(g.joint_layout, f.joint_layout);
  EXPECT_EQ(g.subsets, f.subsets);
  EXPECT_EQ(g.ltm_fingerprint, f.ltm_fingerprint);
  EXPECT_EQ(g.settings.to_json(), f.settings.to_json());
  EXPECT_EQ(g.training_camera.fx_px, f.training_camera.fx_px);
}

TEST(LrfFile, RefusesAnotherKind) {
  save_lrf(temp("kind"), sample_forest());
  {
    H5::H5File file(temp("kind").string(), H5F_ACC_RDWR);
    H5::Group root = file.openGroup("/");
    root.removeAttr("kind");
    core::h5::write_attribute(root, "kind", std::string("holistic-rf"));
  }
  const std::string e = load_error(temp("kind"));
  EXPECT_NE(e.find("kind"), std::string::npos) << e;
  EXPECT_NE(e.find("holistic-rf"), std::string::npos) << e;
}

TEST(LrfFile, RefusesANonFiniteDivisionOffset) {
  LrfForest f = sample_forest();
  f.trees[1].stages[0].division_mm[4] = std::numeric_limits<float>::quiet_NaN();
  save_lrf(temp("nan"), f);
  const std::string e = load_error(temp("nan"));
  EXPECT_NE(e.find("division_mm"), std::string::npos) << e;
  EXPECT_NE(e.find("tree 1 stage 0"), std::string::npos) << e;
}

TEST(LrfFile, RefusesAnImplausibleOffset) {
  LrfForest f = sample_forest();
  f.trees[0].stages[1].division_mm[0] = 1e5f;
  save_lrf(temp("far"), f);
  EXPECT_NE(load_error(temp("far")).find("division_mm"), std::string::npos);
}

TEST(LrfFile, RefusesAnLtmThatIsNotATree) {
  save_lrf(temp("ltm"), sample_forest());
  {
    H5::H5File file(temp("ltm").string(), H5F_ACC_RDWR);
    H5::Group ltm = file.openGroup("/ltm");
    ltm.unlink("left");
    std::vector<std::int32_t> left(31, -1);  // no vertex has a left child: not a binary tree
    core::h5::write_dataset(ltm, "left", {left.size()}, left.data(), {});
  }
  const std::string e = load_error(temp("ltm"));
  EXPECT_NE(e.find("ltm"), std::string::npos) << e;
}

TEST(LrfFile, RefusesAStageOfAnotherVertex) {
  save_lrf(temp("vertex"), sample_forest());
  {
    H5::H5File file(temp("vertex").string(), H5F_ACC_RDWR);
    H5::Group g = file.openGroup("/trees/0/1");
    g.removeAttr("vertex");
    core::h5::write_attribute(g, "vertex", std::int64_t{0});  // the root's, not stage 1's
  }
  EXPECT_NE(load_error(temp("vertex")).find("'vertex'"), std::string::npos);
}

TEST(LrfFile, RefusesADivisionReferenceOutOfRange) {
  save_lrf(temp("ref"), sample_forest());
  {
    H5::H5File file(temp("ref").string(), H5F_ACC_RDWR);
    H5::Group g = file.openGroup("/trees/0/0");
    g.removeAttr("root");
    core::h5::write_attribute(g, "root", std::int64_t{-5});  // division node 4 of 1
  }
  EXPECT_NE(load_error(temp("ref")).find("'root'"), std::string::npos);
}

}  // namespace
}  // namespace hf::lrf
