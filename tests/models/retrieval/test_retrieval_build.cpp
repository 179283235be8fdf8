// Building the databases (train/retrieval_database_build.hpp): the same seed writes the same bytes
// on one and on two threads; a different seed does not; the small database is drawn from the large.
#include "train/retrieval_database_build.hpp"

#include "datasets/core/error.hpp"
#include "models/retrieval/retrieval_file.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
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

TEST(RetrievalBuild, ASmallDatabaseLargerThanTheLargeIsRefused) {
  train::RetrievalBuildSettings s = tiny_settings(1);
  s.small_entries = 30;
  EXPECT_THROW(train::build_retrieval_database(s, "test"), core::Error);
}

}  // namespace
}  // namespace hf::retrieval
