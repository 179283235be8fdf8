// Main of every handforge test executable. ctest runs each test in a process of its own, two at
// a time: giving each process a private TMPDIR (which std::filesystem::temp_directory_path()
// honours) keeps tests that write fixtures or outputs under fixed names from trampling each
// other. The folder is removed at exit unless HF_KEEP_TEST_TMP is set.
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <system_error>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/hf_test_XXXXXX";
  const char* dir = mkdtemp(pattern.data());
  if (dir) setenv("TMPDIR", dir, 1);
  const int rc = RUN_ALL_TESTS();
  if (dir && !std::getenv("HF_KEEP_TEST_TMP")) {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  return rc;
}
