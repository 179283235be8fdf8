// A small LRF learns the toy packs' known pose mapping (better than the mean offsets from ρ0), its
// error regressor grows layers on the validation subset, and the same seed gives the same model file,
// byte for byte, on 1 and 2 threads.
#include "datasets/core/error.hpp"
#include "datasets/pack_list.hpp"
#include "models/latent_tree/random_latent_tree.hpp"
#include "models/lrf/lrf_file.hpp"
#include "models/lrf/lrf_prediction.hpp"
#include "models/lrf/lrf_trainer.hpp"
#include "toy_forests.hpp"
#include "toy_pose_pack.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <omp.h>

namespace hf::lrf {
namespace {

namespace fs = std::filesystem;

class LrfToyPacks : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / "lrf_toy";
    fs::create_directories(dir_);
    pose_regression::testing::write_toy_pose_pack(train_pack(), 90, 11);
    pose_regression::testing::write_toy_pose_pack(test_pack(), 30, 12);
  }
  static fs::path train_pack() { return dir_ / "train.h5"; }
  static fs::path test_pack() { return dir_ / "test.h5"; }
  static inline fs::path dir_;
};

LrfSettings toy_settings() {
  LrfSettings s;
  s.segmentation = "all-valid";
  s.trees = 4;
  s.max_depth = 10;
  s.candidate_features = 60;
  s.min_samples_to_split = 4;
  s.min_samples_per_child = 1;
  s.jitter_copies = 2;
  s.jitter_mm = 3;
  s.offset_radius_px_m = 30;
  s.subsets = 2;  // stage 0 on S_0, every deeper stage on S_0 ∪ S_1; the root's error regressor on S_1
  s.error_min_samples = 4;
  s.seed = 7;
  return s;
}

LrfForest train(const fs::path& pack, const LrfSettings& s, const latent_tree::LatentTreeModel& ltm) {
  const datasets::PackList data({pack});
  return train_lrf(build_lrf_training_set(data, s, "icvl", subset_count(ltm, s)), ltm, s);
}

double mean_error_mm(const LrfForest& f, const fs::path& pack) {
  const datasets::PackList data({pack});
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const datasets::Frame frame = data.load(i);
    const LrfPrediction p = predict_lrf(f, frame);
    for (int j = 0; j < f.joint_count; ++j) sum += (p.joints.xyz_mm.col(j) - frame.joints.xyz_mm.col(j)).norm(), ++n;
  }
  return sum / n;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST_F(LrfToyPacks, LearnsTheKnownPoseMappingBetterThanTheMeanOffsets) {
  const latent_tree::LatentTreeModel ltm = latent_tree::random_latent_tree(16, 3);
  const LrfForest f = train(train_pack(), toy_settings(), ltm);
  ASSERT_EQ(f.trees.size(), 4u);
  ASSERT_EQ(f.trees[0].stages.size(), 15u);
  const double error = mean_error_mm(f, test_pack());
  pose_regression::PoseRegressionSettings baseline_settings =
      pose_regression::testing::toy_settings(pose_regression::PoseRegressionKind::kHolistic);
  const double baseline = pose_regression::testing::mean_offset_baseline_error_mm(train_pack(), test_pack(), baseline_settings);
  EXPECT_GT(baseline, 25.0);
  EXPECT_LT(error, 0.5 * baseline) << "LRF " << error << " mm, mean offsets from rho0 " << baseline << " mm";
}

TEST_F(LrfToyPacks, TheErrorRegressorGrowsLayersOnTheValidationSubset) {
  const latent_tree::LatentTreeModel ltm = latent_tree::random_latent_tree(16, 3);
  LrfSettings s = toy_settings();
  const LrfForest with = train(train_pack(), s, ltm);
  s.error_regressor = false;
  const LrfForest without = train(train_pack(), s, ltm);
  std::int32_t grafted = 0;
  for (const auto& t : with.trees) grafted += t.stages[0].error_split_nodes;  // only the root stage has S_{d+1} = S_1
  EXPECT_GT(grafted, 0);
  for (const auto& t : without.trees)
    for (const auto& st : t.stages) EXPECT_EQ(st.error_split_nodes, 0);
  for (std::size_t t = 0; t < with.trees.size(); ++t)
    for (std::size_t k = 1; k < with.trees[t].stages.size(); ++k) EXPECT_EQ(with.trees[t].stages[k], without.trees[t].stages[k]);
}

TEST_F(LrfToyPacks, SameSeedSameModelFileOnAnyThreadCount) {
  const latent_tree::LatentTreeModel ltm = latent_tree::random_latent_tree(16, 5);
  const int threads = omp_get_max_threads();
  std::string file[2];
  for (int k = 0; k < 2; ++k) {
    omp_set_num_threads(k + 1);
    LrfForest f = train(train_pack(), toy_settings(), ltm);
    f.provenance.tool = "test";
    const fs::path p = dir_ / ("threads" + std::to_string(k + 1) + ".h5");
    save_lrf(p, f);
    file[k] = bytes(p);
  }
  omp_set_num_threads(threads);
  EXPECT_FALSE(file[0].empty());
  EXPECT_EQ(file[0], file[1]);
}

TEST_F(LrfToyPacks, AnLtmOfOtherJointsIsRefused) {
  const datasets::PackList data({train_pack()});
  const LrfSettings s = toy_settings();
  const LrfTrainingSet set = build_lrf_training_set(data, s, "icvl", 2);
  EXPECT_THROW(train_lrf(set, latent_tree::random_latent_tree(21, 1), s), core::Error);
}

}  // namespace
}  // namespace hf::lrf
