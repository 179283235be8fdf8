// libFuzzer target: MAT-file reading through matio (and the NYU label reader on top) must turn any
// bytes into arrays or one hf::Error. matio reads from a path, so each input goes through a file.
#include "datasets/error.hpp"
#include "datasets/mat_file.hpp"
#include "datasets/nyu_labels.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/hf_fuzz_mat_" + std::to_string(static_cast<long>(::getpid())) + ".mat";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const hf::MatFile mat(path);
    for (const std::string& name : mat.variable_names()) {
      try {
        (void)mat.read_array(name);
      } catch (const hf::Error&) {
      }
      try {
        (void)mat.read_strings(name);
      } catch (const hf::Error&) {
      }
    }
  } catch (const hf::Error&) {
  }
  try {
    const hf::NyuLabels labels(path);
    (void)labels.max_uvd_xyz_disagreement_mm(1, hf::nyu_camera());
  } catch (const hf::Error&) {
  }
  return 0;
}
