// HSO's training, model file and search on a few synthetic frames.
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/hso/hso_file.hpp"
#include "models/hso/hso_search.hpp"
#include "models/hso/hso_trainer.hpp"
#include "synthetic_hands.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <omp.h>

namespace hf::hso {
namespace {

HsoSettings small_settings() {
  HsoSettings s;
  s.trees = 2;
  s.max_depth = 6;
  s.candidate_features = 20;
  s.samples_per_image = 3;
  s.segmentation = "all-valid";
  s.search.hypotheses = 3;
  s.search.samples = 5;
  return s;
}

std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class HsoModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { hands_ = new testing::SyntheticHands(16, 5); }
  static void TearDownTestSuite() { delete hands_; }
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("hso_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  HsoModel train(const HsoSettings& s) const {
    const HsoTrainingSet set = build_hso_training_set(*hands_, hands_->poses(), *hands_->kinematics(), s);
    HsoModel m = train_hso_model(set, s);
    m.provenance = core::Provenance{"test", "0", "none", s.seed, {}};
    return m;
  }
  static testing::SyntheticHands* hands_;
  std::filesystem::path dir_;
};
testing::SyntheticHands* HsoModelTest::hands_ = nullptr;

TEST_F(HsoModelTest, TrainingSetHasEveryPartialPosesSamples) {
  const HsoSettings s = small_settings();
  const HsoTrainingSet set = build_hso_training_set(*hands_, hands_->poses(), *hands_->kinematics(), s);
  ASSERT_EQ(set.images.size(), hands_->size());
  for (int p = 0; p < kPartialPoseCount; ++p) {
    EXPECT_EQ(set.partial[p].size(), hands_->size() * 3) << p;
    EXPECT_EQ(set.partial[p].zeta_mm.size(), set.partial[p].size() * partial_poses()[p].zeta_dims()) << p;
  }
  // Sample 0 is unjittered: layer 1's θ is the wrist's offset from the centroid, which ζ equals.
  for (int a = 0; a < 3; ++a) EXPECT_FLOAT_EQ(set.partial[0].theta[a], set.partial[0].zeta_mm[a]);
}

TEST_F(HsoModelTest, SameSeedSameModelBytesOnOneAndTwoThreads) {
  const HsoSettings s = small_settings();
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  save_hso_model(dir_ / "one.h5", train(s));
  omp_set_num_threads(2);
  save_hso_model(dir_ / "two.h5", train(s));
  omp_set_num_threads(threads);
  EXPECT_EQ(bytes_of(dir_ / "one.h5"), bytes_of(dir_ / "two.h5"));
  HsoSettings other = s;
  other.seed = 2;
  save_hso_model(dir_ / "other.h5", train(other));
  EXPECT_NE(bytes_of(dir_ / "one.h5"), bytes_of(dir_ / "other.h5"));
}

TEST_F(HsoModelTest, FileRoundTripKeepsEveryTable) {
  const HsoModel m = train(small_settings());
  save_hso_model(dir_ / "m.h5", m);
  const HsoModel back = load_hso_model(dir_ / "m.h5");
  for (int p = 0; p < kPartialPoseCount; ++p) {
    ASSERT_EQ(back.forests[p].trees.size(), m.forests[p].trees.size());
    for (std::size_t t = 0; t < m.forests[p].trees.size(); ++t) EXPECT_EQ(back.forests[p].trees[t], m.forests[p].trees[t]);
    EXPECT_EQ(back.forests[p].leaf_first_cluster, m.forests[p].leaf_first_cluster);
    EXPECT_EQ(back.forests[p].cluster_theta_mean, m.forests[p].cluster_theta_mean);
    EXPECT_EQ(back.forests[p].cluster_theta_std, m.forests[p].cluster_theta_std);
  }
  save_hso_model(dir_ / "again.h5", back);
  EXPECT_EQ(bytes_of(dir_ / "m.h5"), bytes_of(dir_ / "again.h5"));
}

TEST_F(HsoModelTest, LoaderRefusesDimensionsOfAnotherPartialPose) {
  save_hso_model(dir_ / "m.h5", train(small_settings()));
  {
    H5::H5File f((dir_ / "m.h5").string(), H5F_ACC_RDWR);
    H5::Group g = f.openGroup("/partial_poses/3");
    g.removeAttr("zeta_dims");
    core::h5::write_attribute(g, "zeta_dims", std::int64_t{6});
  }
  try {
    load_hso_model(dir_ / "m.h5");
    FAIL() << "a wrong dimension was read";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("partial pose 3"), std::string::npos) << e.what();
  }
}

TEST_F(HsoModelTest, SearchKeepsTheHypothesisOfLowestGoldenEnergyAndIsSeeded) {
  const HsoModel m = train(small_settings());
  const HsoSearch search(m, hands_->kinematics(), hand::JointLimits::anatomical());
  const datasets::Frame f = hands_->load(0);
  const ObservedFrame observed = observe_frame(m, f);
  ASSERT_TRUE(observed.centroid.valid);
  // An oracle golden energy: the canonical joints' distance to the truth.
  auto oracle = [&](const hand::HandPose& pose) {
    const datasets::JointPositions j = hands_->kinematics()->canonical_joints(pose);
    return (j.xyz_mm - f.joints.xyz_mm).colwise().norm().sum();
  };
  const SearchResult r = search.search(observed, m.settings.search, 7, 0, oracle);
  ASSERT_TRUE(r.valid);
  ASSERT_EQ(r.hypotheses.size(), 3u);
  for (const Hypothesis& h : r.hypotheses) EXPECT_LE(r.golden, oracle(h.pose));
  EXPECT_DOUBLE_EQ(r.golden, oracle(r.pose));
  const SearchResult again = search.search(observed, m.settings.search, 7, 0, oracle);
  EXPECT_EQ(again.pose.to_vector(), r.pose.to_vector());
  const SearchResult other = search.search(observed, m.settings.search, 8, 0, oracle);
  EXPECT_NE(other.hypotheses[0].pose.to_vector(), r.hypotheses[0].pose.to_vector());
  // The training frame's own pose is found to within a few centimetres per joint.
  EXPECT_LT(r.golden / 21.0, 60.0);
}

}  // namespace
}  // namespace hf::hso
