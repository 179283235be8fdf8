#pragma once
// PNG reading and writing for the loaders (OpenCV's codecs; only image_io.cpp includes OpenCV).
// The PNG header is checked before decoding so that a wrong kind of image gives a precise message:
// every failure is a one-line hf::core::Error naming the file ("missing", "not a PNG", "truncated or
// corrupt", "8-bit RGB, expected 16-bit grayscale").
#include <cstdint>
#include <filesystem>
#include <vector>

namespace hf::datasets {

struct RawImage16 {
  int width_px = 0, height_px = 0;
  std::vector<std::uint16_t> pixels;  // row-major
};

struct RgbImage8 {
  int width_px = 0, height_px = 0;
  std::vector<std::uint8_t> rgb;  // row-major, R G B per pixel
};

// A single-channel 16-bit PNG (ICVL, CVAR, Dexter1, MSHD depth).
RawImage16 read_png_gray16(const std::filesystem::path& path);
// An 8-bit RGB PNG (NYU depth, colour-coded part labels).
RgbImage8 read_png_rgb8(const std::filesystem::path& path);
// NYU's packing of depth into an RGB PNG: depth_mm = (G << 8) | B, R unused.
RawImage16 read_png_nyu_depth(const std::filesystem::path& path);

// Writers for fixtures and exports; written to `<path>.tmp` and renamed.
void write_png_gray16(const std::filesystem::path& path, const RawImage16& image);
void write_png_rgb8(const std::filesystem::path& path, const RgbImage8& image);

}  // namespace hf::datasets
