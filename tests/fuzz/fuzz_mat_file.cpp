// libFuzzer target: MAT-file reading through matio (and the NYU label reader on top) must turn any
// bytes into arrays or one hf::core::Error. matio reads from a path, so each input goes through a file: an
// in-memory one (memfd, read through /proc/self/fd) because truncating a disk file for every input
// cost ~2 ms of ext4 block freeing, more than the reading itself.
#include "datasets/core/error.hpp"

#include "datasets/mat_file.hpp"
#include "datasets/nyu_labels.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <sys/mman.h>
#include <unistd.h>

namespace {

// Writes the input where matio can open it by name; returns that name ("" when it cannot).
std::string input_file(const std::uint8_t* data, std::size_t size) {
  static const int memfd = ::memfd_create("hf_fuzz_mat", 0);
  if (memfd >= 0) {
    const bool written = ::ftruncate(memfd, 0) == 0 && ::pwrite(memfd, data, size, 0) == static_cast<ssize_t>(size);
    return written ? "/proc/self/fd/" + std::to_string(memfd) : std::string();
  }
  static const std::string path = "/tmp/hf_fuzz_mat_" + std::to_string(static_cast<long>(::getpid())) + ".mat";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return {};
  const bool written = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && written ? path : std::string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = input_file(data, size);
  if (path.empty()) return 0;
  try {
    const hf::datasets::MatFile mat(path);
    for (const std::string& name : mat.variable_names()) {
      try {
        (void)mat.read_array(name);
      } catch (const hf::core::Error&) {
      }
      try {
        (void)mat.read_strings(name);
      } catch (const hf::core::Error&) {
      }
    }
  } catch (const hf::core::Error&) {
  }
  try {
    const hf::datasets::NyuLabels labels(path);
    (void)labels.max_uvd_xyz_disagreement_mm(1, hf::datasets::nyu_camera());
  } catch (const hf::core::Error&) {
  }
  return 0;
}
