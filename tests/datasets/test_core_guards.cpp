#include "datasets/core/error.hpp"
#include "datasets/core/output_paths.hpp"
#include "datasets/core/parallel_failures.hpp"

#include "tests/datasets/error_of.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <omp.h>

namespace hf::datasets {

namespace fs = std::filesystem;
using test::error_of;

TEST(OutputPaths, OutputOntoInputNamesBothFlagsAndThePath) {
  const fs::path dir = fs::temp_directory_path() / "hf_test_output_paths";
  fs::create_directories(dir);
  std::ofstream(dir / "in.h5") << "x";
  const std::string e = error_of([&] { core::check_outputs_distinct({{"--data", dir / "in.h5"}}, {.files = {{"--out", dir / "." / "in.h5"}}}); });
  EXPECT_NE(e.find("--out"), std::string::npos);
  EXPECT_NE(e.find("--data"), std::string::npos);
  EXPECT_NE(e.find("in.h5"), std::string::npos);
  fs::create_symlink(dir / "in.h5", dir / "link.h5");
  EXPECT_NE(error_of([&] { core::check_outputs_distinct({{"--data", dir / "in.h5"}}, {.files = {{"--out", dir / "link.h5"}}}); }), "");
  fs::remove_all(dir);
}

TEST(OutputPaths, DistinctOutputsAndEmptyFlagsPass) {
  EXPECT_EQ(error_of([] {
              core::check_outputs_distinct({{"--data", "a.h5"}, {"--config", ""}},
                                           {.files = {{"--out", "b.h5"}, {"--json", ""}}, .folders = {{"--out-dir", "d"}}});
            }),
            "");
}

TEST(OutputPaths, TwoOutputsNotYetMadeClash) {
  EXPECT_NE(error_of([] { core::check_outputs_distinct({}, {.files = {{"--out", "g.h5"}, {"--json", "./g.h5"}}}); }), "");
}

TEST(OutputPaths, ReplacedFolderHoldingAnInputIsRefused) {
  const fs::path dir = fs::temp_directory_path() / "hf_test_replaced";
  EXPECT_NE(error_of([&] { core::check_outputs_distinct({{"--pack", dir / "p.h5"}}, {.replaced_folders = {{"--out", dir}}}); }), "");
  EXPECT_EQ(error_of([&] { core::check_outputs_distinct({{"--pack", dir / "p.h5"}}, {.folders = {{"--out-dir", dir}}}); }), "");
}

TEST(OutputPaths, NamesUnderAnOutputFolderStayInside) {
  EXPECT_EQ(core::checked_relative_name("--sequence", "synth/a"), fs::path("synth/a"));
  EXPECT_NE(error_of([] { core::checked_relative_name("--sequence", "../../escape"); }), "");
  EXPECT_NE(error_of([] { core::checked_relative_name("--sequence", "/tmp/x"); }), "");
  EXPECT_NE(error_of([] { core::checked_relative_name("--sequence", ""); }), "");
}

TEST(ParallelFailures, LowestFailingIterationWinsOnAnyThreadCount) {
  for (int threads : {1, 2, 4}) {
    core::ParallelFailures failures;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int i = 0; i < 64; ++i)
      failures.run(static_cast<std::size_t>(i), [&] {
        if (i % 7 == 5) throw core::Error("frame " + std::to_string(i));
      });
    EXPECT_TRUE(failures.failed());
    EXPECT_EQ(error_of([&] { failures.rethrow(); }), "frame 5") << threads << " threads";
  }
}

TEST(ParallelFailures, NoFailureRethrowsNothing) {
  core::ParallelFailures failures;
  failures.run(0, [] {});
  EXPECT_FALSE(failures.failed());
  EXPECT_NO_THROW(failures.rethrow());
}

}  // namespace hf::datasets
