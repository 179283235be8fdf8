// hfrt_sanitized MODEL.hfrt FRAME.u16 WIDTH HEIGHT: the reader alone (C++17, the standard library
// and the C API), built with -fsanitize=address,undefined: loads the model, labels the frame as
// uint16 and float through the C API, then loads every truncation of the file and every file with
// one byte flipped, labelling those that load. Exit 0 when every call behaved (a sanitizer report
// aborts the run); any unexpected status fails it.
#include "handforge_runtime.h"
#include "handforge_runtime.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

namespace {
std::vector<unsigned char> read_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int fail(const char* what, const char* message) {
  std::fprintf(stderr, "hfrt_sanitized: %s: %s\n", what, message);
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) return fail("usage", "hfrt_sanitized MODEL.hfrt FRAME.u16 WIDTH HEIGHT");
  const std::vector<unsigned char> model_bytes = read_file(argv[1]), frame_bytes = read_file(argv[2]);
  const int width = std::atoi(argv[3]), height = std::atoi(argv[4]);
  if (model_bytes.empty() || frame_bytes.size() != 2u * static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    return fail("inputs", "missing model or a frame of the wrong size");
  std::vector<std::uint16_t> depth(frame_bytes.size() / 2);
  std::vector<float> depth_f(depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i)
    depth[i] = static_cast<std::uint16_t>(frame_bytes[2 * i] | frame_bytes[2 * i + 1] << 8), depth_f[i] = depth[i];
  const hfrt_intrinsics camera{240.99, 240.96, 160, 120, 0};
  char message[512];

  hfrt_model* model = nullptr;
  if (hfrt_model_load_file(argv[1], &model, message, sizeof message) != HFRT_OK) return fail("load", message);
  hfrt_result *a = nullptr, *b = nullptr;
  if (hfrt_label_u16(model, depth.data(), width, height, &camera, nullptr, &a, message, sizeof message) != HFRT_OK ||
      hfrt_label_f32(model, depth_f.data(), width, height, &camera, nullptr, &b, message, sizeof message) != HFRT_OK)
    return fail("label", message);
  const std::size_t n = hfrt_result_pixel_count(a);
  if (n == 0 || n != hfrt_result_pixel_count(b)) return fail("label", "no hand pixels, or uint16 and float disagree");
  for (std::size_t i = 0; i < static_cast<std::size_t>(width) * height; ++i)
    if (hfrt_result_labels(a)[i] != hfrt_result_labels(b)[i]) return fail("label", "uint16 and float labels differ");
  int joints = 0;
  double xyz[3];
  for (int j = 0; j < 21; ++j) joints += hfrt_result_joint(a, j, xyz);
  std::printf("hfrt_sanitized: %zu hand pixels, %d joints\n", n, joints);
  hfrt_result_free(a);
  hfrt_result_free(b);
  hfrt_model_free(model);

  // Hostile variants: truncations at every length, and one flipped byte at a time.
  std::size_t loaded = 0;
  auto try_bytes = [&](const std::vector<unsigned char>& bytes) -> bool {
    hfrt_model* m = nullptr;
    const hfrt_status s = hfrt_model_load_memory(bytes.data(), bytes.size(), &m, message, sizeof message);
    if (s != HFRT_OK) return s == HFRT_ERROR_FORMAT || s == HFRT_ERROR_VERSION;
    ++loaded;
    hfrt_result* r = nullptr;
    const double centre[3] = {0, 0, 600};
    const hfrt_status l = hfrt_label_u16(m, depth.data(), width, height, &camera, centre, &r, message, sizeof message);
    hfrt_result_free(r);
    hfrt_model_free(m);
    return l == HFRT_OK || l == HFRT_ERROR_ARGUMENT;
  };
  for (std::size_t len = 0; len < model_bytes.size(); ++len)
    if (!try_bytes(std::vector<unsigned char>(model_bytes.begin(), model_bytes.begin() + static_cast<std::ptrdiff_t>(len))))
      return fail("truncated", message);
  // Every byte of the header, table and settings, then a spread over the rest (the trees and leaves).
  const std::size_t step = model_bytes.size() > 4096 ? model_bytes.size() / 2048 : 1;
  for (std::size_t i = 0; i < model_bytes.size(); i += i < 512 ? 1 : step) {
    std::vector<unsigned char> bytes = model_bytes;
    bytes[i] ^= 0xff;
    if (!try_bytes(bytes)) return fail("flipped byte", message);
  }
  std::printf("hfrt_sanitized: hostile variants handled (%zu of them loaded and labelled)\n", loaded);
  return 0;
}
