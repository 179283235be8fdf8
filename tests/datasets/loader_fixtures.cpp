#include "tests/datasets/loader_fixtures.hpp"

#include "datasets/image_io.hpp"

#include <fstream>
#include <random>
#include <stdexcept>
#include <unistd.h>

namespace hf::datasets::test {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& name)
    : path_(fs::temp_directory_path() / ("hf_" + name + "_" + std::to_string(static_cast<long>(::getpid())))) {
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write fixture " + path.string());
}

void write_depth_disc(const fs::path& path, int width, int height, double cu, double cv, std::uint16_t near_mm,
                      std::uint16_t background) {
  fs::create_directories(path.parent_path());
  RawImage16 img{width, height, std::vector<std::uint16_t>(static_cast<std::size_t>(width) * height, background)};
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      if ((u - cu) * (u - cu) + (v - cv) * (v - cv) <= 400.0) img.pixels[static_cast<std::size_t>(v) * width + u] = near_mm;
  write_png_gray16(path, img);
}

fs::path shared_data() { return fs::path(HANDFORGE_SHARED_DATA); }

bool has_shared_data(const std::string& relative) { return fs::exists(shared_data() / relative); }

}  // namespace hf::datasets::test
