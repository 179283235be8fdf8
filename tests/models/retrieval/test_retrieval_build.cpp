// Building the databases (train/retrieval_database_build.hpp): the same seed writes the same bytes
// on one and on two threads; a different seed does not; the small database is drawn from the large.
#include "train/retrieval_database_build.hpp"

#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"
#include "labeling/pose_params.hpp"
#include "labeling/synthetic_frames.hpp"
#include "models/retrieval/retrieval_file.hpp"
#include "models/retrieval/retrieval_search.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <algorithm>
#include <iterator>
#include <omp.h>

namespace hf::retrieval {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

train::RetrievalBuildSettings tiny_settings(std::uint64_t seed) {
  train::RetrievalBuildSettings s;
  s.synth.seed = seed;
  s.entries = 24, s.small_entries = 8, s.pca_rows = 8, s.image_dimension = 6, s.pose_dimension = 4;
  return s;
}

fs::path build_with(int threads, std::uint64_t seed, const std::string& name) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  const RetrievalDatabase db = train::build_retrieval_database(tiny_settings(seed), "test");
  omp_set_num_threads(before);
  const fs::path path = fs::temp_directory_path() / "retrieval_build_test" / name;
  fs::create_directories(path.parent_path());
  save_retrieval_database(path, db);
  return path;
}

TEST(RetrievalBuild, SameSeedSameBytesOnOneAndTwoThreads) {
  const fs::path one = build_with(1, 5, "one.h5"), two = build_with(2, 5, "two.h5"), other = build_with(2, 6, "other.h5");
  EXPECT_EQ(bytes_of(one), bytes_of(two));
  EXPECT_NE(bytes_of(one), bytes_of(other));
  const RetrievalDatabase db = load_retrieval_database(one);
  EXPECT_EQ(db.size(), 24u);
  EXPECT_EQ(db.small_size(), 8u);
  EXPECT_EQ(db.small_entries.front(), 0u);
  EXPECT_EQ(db.image_pca.dimension(), 6);
  EXPECT_EQ(db.provenance.seed, 5u);
}

// Real frames (here a synthetic pack standing in for hf-label relabel's: joints and /pose) join both
// databases after the rendered entries: each its annotated joints relative to its own centroid, its
// pose from the pack's /pose, its own tiny image; and a real frame searched finds its own entry.
TEST(RetrievalBuild, RealFramesJoinBothDatabasesAndFindThemselves) {
  const fs::path dir = fs::temp_directory_path() / "retrieval_build_test";
  fs::create_directories(dir);
  labeling::SynthSettings real = tiny_settings(11).synth;
  real.frames = 5;
  const fs::path pack = dir / "real.h5";
  labeling::write_synthetic_pack(real, pack, "test");
  train::RetrievalBuildSettings s = tiny_settings(5);
  s.real_packs = {pack};
  const RetrievalDatabase db = train::build_retrieval_database(s, "test");
  ASSERT_EQ(db.size(), 24u + 5u);
  ASSERT_EQ(db.small_size(), 8u + 5u);
  EXPECT_EQ(db.training_data.at("real").at("first_entry"), 24);
  const datasets::DatasetPack frames(pack);
  const SearchIndex index = build_search_index(db);
  SearchSettings kd;
  kd.stage = SearchStage::kKdTree;
  for (std::size_t r = 0; r < 5; ++r) {
    EXPECT_EQ(db.small_entries[8 + r], 24u + r);
    const datasets::Frame f = frames.load(r);
    const std::optional<NormalisedQuery> q = normalise_hand(f, segmentation::hand_region(f, db.segmentation), db.tiny);
    ASSERT_TRUE(q);
    EXPECT_TRUE(std::equal(q->tiny.begin(), q->tiny.end(), db.tiny_of_small(8 + r)));
    const Eigen::VectorXf joints = db.joints_of(24 + r);
    EXPECT_NEAR(joints(0), f.joints.xyz_mm(0, 0) - q->centre_mm(0), 1e-3);
    EXPECT_NEAR(joints(3 * 20 + 2), f.joints.xyz_mm(2, 20) - q->centre_mm(2), 1e-3);
    const std::vector<double> params = frames.pose(r);
    EXPECT_NEAR(db.poses[(24 + r) * hand::kPoseDofs + 6], labeling::pose_from_params(params).to_vector()(6), 1e-5);
    RetrievalTracker tracker(db, index, kd);
    EXPECT_EQ(tracker.search(*q).best_small, 8u + r);
  }
  // A pack without /pose is refused, naming the pack.
  const fs::path bare = dir / "bare.h5";
  {
    datasets::PackHeader h = frames.header();
    h.pose_param_names.clear();
    datasets::DatasetPackWriter w(bare, h);
    w.append(frames.load(0));
    w.commit();
  }
  s.real_packs = {bare};
  try {
    train::build_retrieval_database(s, "test");
    FAIL() << "a pack without /pose was accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bare.h5"), std::string::npos) << e.what();
  }
}

TEST(RetrievalBuild, ASmallDatabaseLargerThanTheLargeIsRefused) {
  train::RetrievalBuildSettings s = tiny_settings(1);
  s.small_entries = 30;
  EXPECT_THROW(train::build_retrieval_database(s, "test"), core::Error);
}

}  // namespace
}  // namespace hf::retrieval
