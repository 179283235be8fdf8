#pragma once
// Fixture writers for the loader tests: each writes a small dataset in the exact on-disk format of
// the benchmark it imitates, into a fresh temporary directory removed at the end of the test.
#include "datasets/camera.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hf::datasets::test {

class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& p) const { return path_ / p; }

 private:
  std::filesystem::path path_;
};

void write_text(const std::filesystem::path& path, const std::string& text);
// A 16-bit depth image whose pixel (u, v) is `background` except a disc of radius 20 px around
// (cu, cv) at depth `near_mm`.
void write_depth_disc(const std::filesystem::path& path, int width, int height, double cu, double cv,
                      std::uint16_t near_mm, std::uint16_t background);
std::filesystem::path shared_data();  // HANDFORGE_SHARED_DATA
bool has_shared_data(const std::string& relative);

}  // namespace hf::datasets::test
