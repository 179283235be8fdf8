// The retrieval-db model file: a round trip keeps every table; the reader refuses another kind, a
// missing group, mismatched or out-of-range tables and unphysical values, naming the file.
#include "models/retrieval/retrieval_file.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "toy_database.hpp"

#include <H5Cpp.h>
#include <filesystem>
#include <functional>
#include <gtest/gtest.h>
#include <limits>

namespace hf::retrieval {
namespace {

namespace fs = std::filesystem;

class RetrievalFile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / "retrieval_file_test";
    fs::create_directories(dir_);
    save_retrieval_database(dir_ / "good.h5", testing::toy_database(30, 12, 2));
  }
  // A copy of the good file changed by `edit`; loading it must throw naming the file and `needle`.
  static void expect_refused(const std::string& name, const std::function<void(H5::H5File&)>& edit, const std::string& needle) {
    const fs::path path = dir_ / name;
    fs::copy_file(dir_ / "good.h5", path, fs::copy_options::overwrite_existing);
    {
      H5::H5File f(path.string(), H5F_ACC_RDWR);
      edit(f);
    }
    try {
      load_retrieval_database(path);
      FAIL() << name << ": loaded";
    } catch (const core::Error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  static void replace_dataset(H5::H5File& f, const std::string& name, const std::vector<float>& v, std::vector<hsize_t> dims) {
    f.unlink(name);
    H5::Group root = f.openGroup("/");
    core::h5::write_dataset(root, name, dims, v.data());
  }
  static inline fs::path dir_;
};

TEST_F(RetrievalFile, RoundTripKeepsEveryTable) {
  const RetrievalDatabase a = testing::toy_database(30, 12, 2);
  const RetrievalDatabase b = load_retrieval_database(dir_ / "good.h5");
  EXPECT_EQ(b.poses, a.poses);
  EXPECT_EQ(b.joints_mm, a.joints_mm);
  EXPECT_EQ(b.edges, a.edges);
  EXPECT_EQ(b.small_entries, a.small_entries);
  EXPECT_EQ(b.small_tiny, a.small_tiny);
  EXPECT_TRUE(b.image_pca.axes.isApprox(a.image_pca.axes));
  EXPECT_TRUE(b.pose_pca.mean.isApprox(a.pose_pca.mean));
  EXPECT_EQ(b.camera, a.camera);
  EXPECT_EQ(b.joint_count, a.joint_count);
  EXPECT_EQ(b.provenance.tool, "test");
}

TEST_F(RetrievalFile, RefusesAnotherKind) {
  expect_refused("kind.h5", [](H5::H5File& f) {
    H5::Group root = f.openGroup("/");
    root.removeAttr("kind");
    core::h5::write_attribute(root, "kind", std::string("latent-tree"));
  }, "latent-tree");
}

TEST_F(RetrievalFile, RefusesAMissingCamera) {
  expect_refused("camera.h5", [](H5::H5File& f) { f.unlink("training_camera"); }, "training_camera");
}

TEST_F(RetrievalFile, RefusesAWrongJointCount) {
  expect_refused("joints.h5", [](H5::H5File& f) {
    H5::Group root = f.openGroup("/");
    root.removeAttr("joint_count");
    core::h5::write_attribute(root, "joint_count", std::int64_t{14});
  }, "joint_count");
}

TEST_F(RetrievalFile, RefusesANonFiniteJoint) {
  const RetrievalDatabase a = testing::toy_database(30, 12, 2);
  std::vector<float> joints = a.joints_mm;
  joints[5] = std::numeric_limits<float>::quiet_NaN();
  expect_refused("nan.h5", [&](H5::H5File& f) { replace_dataset(f, "joints_mm", joints, {30, static_cast<hsize_t>(3 * a.joint_count)}); },
                 "joint offset");
}

TEST_F(RetrievalFile, RefusesTablesOfDifferentLengths) {
  const RetrievalDatabase a = testing::toy_database(30, 12, 2);
  std::vector<float> poses(a.poses.begin(), a.poses.begin() + 29 * 26);
  expect_refused("short.h5", [&](H5::H5File& f) { replace_dataset(f, "poses", poses, {29, 26}); }, "different entry counts");
}

TEST_F(RetrievalFile, RefusesASmallEntryOutOfRange) {
  expect_refused("small.h5", [](H5::H5File& f) {
    f.unlink("small_entries");
    H5::Group root = f.openGroup("/");
    std::vector<std::uint32_t> v(12, 0);
    v[3] = 30;
    core::h5::write_dataset(root, "small_entries", {12}, v.data());
  }, "names large entry 30");
}

TEST_F(RetrievalFile, RefusesAGroundTruthSegmentation) {
  expect_refused("segmentation.h5", [](H5::H5File& f) {
    H5::Group root = f.openGroup("/");
    nlohmann::json s = segmentation_json({});
    s["strategy"] = "joint-radius";
    root.removeAttr("segmentation");
    core::h5::write_attribute(root, "segmentation", s.dump());
  }, "joint-radius");
}

TEST_F(RetrievalFile, RefusesAPcaOfTheWrongShape) {
  expect_refused("pca.h5", [](H5::H5File& f) {
    f.unlink("image_pca/mean");
    H5::Group g = f.openGroup("image_pca");
    std::vector<float> v(100, 0.0f);
    core::h5::write_dataset(g, "mean", {100}, v.data());
  }, "image_pca");
}

TEST_F(RetrievalFile, RefusesANonModelFile) {
  const fs::path path = dir_ / "plain.h5";
  { H5::H5File f(path.string(), H5F_ACC_TRUNC); }
  EXPECT_THROW(load_retrieval_database(path), core::Error);
  EXPECT_THROW(load_retrieval_database(dir_ / "absent.h5"), core::Error);
}

}  // namespace
}  // namespace hf::retrieval
