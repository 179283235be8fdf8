#include "datasets/image_io.hpp"

#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "datasets/label_text.hpp"

#include <array>
#include <bit>
#include <csetjmp>
#include <cstring>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <png.h>
#include <system_error>

namespace hf::datasets {

namespace {

struct PngHeader {
  int width = 0, height = 0, bit_depth = 0, colour_type = 0;
};

std::uint32_t big_endian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

const char* colour_type_name(int t) {
  switch (t) {
    case 0: return "grayscale";
    case 2: return "RGB";
    case 3: return "palette";
    case 4: return "grayscale+alpha";
    case 6: return "RGBA";
    default: return "unknown-colour";
  }
}

// The IHDR chunk sits right after the 8-byte signature (PNG spec, section 11.2.2).
PngHeader png_header(const std::string& bytes, const std::filesystem::path& path) {
  static constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature.data(), 8) != 0)
    throw core::Error(fmt::format("{}: not a PNG file", path.string()));
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 8 + 8 + 13 || std::memcmp(p + 12, "IHDR", 4) != 0)
    throw core::Error(fmt::format("{}: PNG is truncated or corrupt (no IHDR header)", path.string()));
  PngHeader h;
  h.width = static_cast<int>(big_endian32(p + 16));
  h.height = static_cast<int>(big_endian32(p + 20));
  h.bit_depth = p[24];
  h.colour_type = p[25];
  if (h.width <= 0 || h.height <= 0 || h.width > 1 << 15 || h.height > 1 << 15)
    throw core::Error(fmt::format("{}: PNG has an implausible size {}x{}", path.string(), h.width, h.height));
  return h;
}

// PNG decoding through libpng with our own error and warning handlers: libpng's default handlers
// print "libpng error: …" / "libpng warning: …" on stderr, which OpenCV's decoder leaves in place,
// so a corrupt file showed a library line before the tool's own. Here libpng's message becomes part
// of the one-line error, and warnings (benign chunks such as a known-incorrect sRGB profile) are
// dropped unless the decoding fails.
struct PngSource {
  const unsigned char* data = nullptr;
  std::size_t size = 0, pos = 0;
  std::string error, warning;
};

extern "C" {
[[noreturn]] void png_error_to_source(png_structp png, png_const_charp message) {
  static_cast<PngSource*>(png_get_error_ptr(png))->error = message ? message : "unknown libpng error";
  png_longjmp(png, 1);
}
void png_warning_to_source(png_structp png, png_const_charp message) {
  auto* source = static_cast<PngSource*>(png_get_error_ptr(png));
  if (source->warning.empty() && message) source->warning = message;
}
void png_read_from_source(png_structp png, png_bytep out, png_size_t n) {
  auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > source->size - source->pos) png_error(png, "the file ends inside a chunk");
  std::memcpy(out, source->data + source->pos, n);
  source->pos += n;
}
}

struct DecodedPng {
  int width = 0, height = 0, channels = 0, bit_depth = 0;
  std::vector<unsigned char> pixels;  // rows of width * channels samples; 16-bit samples in host order
  std::vector<png_bytep> rows;
};

// Only C calls and no C++ object is created between setjmp and a possible longjmp; `out` lives in
// the caller. Returns false when libpng reported an error (its message is in source.error).
bool decode_png_rows(png_structp png, png_infop info, PngSource& source, bool want_rgb8, DecodedPng& out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, &source, png_read_from_source);
  png_read_info(png, info);
  const int colour = png_get_color_type(png, info);
  if (want_rgb8) {
    if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (colour & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  } else {
    png_set_swap(png);  // PNG stores 16-bit samples big-endian; the host here is little-endian
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out.width = static_cast<int>(png_get_image_width(png, info));
  out.height = static_cast<int>(png_get_image_height(png, info));
  out.channels = png_get_channels(png, info);
  out.bit_depth = png_get_bit_depth(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  out.pixels.resize(row_bytes * static_cast<std::size_t>(out.height));
  out.rows.resize(static_cast<std::size_t>(out.height));
  for (int v = 0; v < out.height; ++v) out.rows[static_cast<std::size_t>(v)] = out.pixels.data() + row_bytes * static_cast<std::size_t>(v);
  png_read_image(png, out.rows.data());
  png_read_end(png, nullptr);
  return true;
}

DecodedPng decode(const std::string& bytes, const std::filesystem::path& path, bool want_rgb8) {
  static_assert(std::endian::native == std::endian::little, "png_set_swap assumes a little-endian host");
  PngSource source{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0, {}, {}};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &source, png_error_to_source, png_warning_to_source);
  if (!png) throw core::Error(fmt::format("{}: PNG cannot be decoded (libpng could not start)", path.string()));
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw core::Error(fmt::format("{}: PNG cannot be decoded (libpng could not start)", path.string()));
  }
  DecodedPng out;
  const bool ok = decode_png_rows(png, info, source, want_rgb8, out);
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok)
    throw core::Error(fmt::format("{}: PNG is truncated or corrupt ({}{})", path.string(), source.error,
                                  source.warning.empty() ? "" : "; warning: " + source.warning));
  out.rows.clear();
  return out;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::Error(fmt::format("{}: image is missing", path.string()));
  return read_text_file(path);
}

void write_encoded(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> encoded;
  if (!cv::imencode(".png", image, encoded)) throw core::Error(fmt::format("{}: PNG encoding failed", path.string()));
  core::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
}

}  // namespace

RawImage16 read_png_gray16(const std::filesystem::path& path) {
  const std::string bytes = read_bytes(path);
  const PngHeader h = png_header(bytes, path);
  if (h.bit_depth != 16 || h.colour_type != 0)
    throw core::Error(fmt::format("{}: PNG is {}-bit {}, expected 16-bit grayscale depth", path.string(), h.bit_depth,
                            colour_type_name(h.colour_type)));
  const DecodedPng m = decode(bytes, path, false);
  if (m.channels != 1 || m.bit_depth != 16)
    throw core::Error(fmt::format("{}: PNG did not decode to 16-bit grayscale", path.string()));
  RawImage16 out{m.width, m.height, {}};
  out.pixels.resize(static_cast<std::size_t>(m.width) * m.height);
  std::memcpy(out.pixels.data(), m.pixels.data(), out.pixels.size() * 2);
  return out;
}

RgbImage8 read_png_rgb8(const std::filesystem::path& path) {
  const std::string bytes = read_bytes(path);
  const PngHeader h = png_header(bytes, path);
  if (h.bit_depth != 8 || (h.colour_type != 2 && h.colour_type != 6 && h.colour_type != 3))
    throw core::Error(fmt::format("{}: PNG is {}-bit {}, expected 8-bit RGB", path.string(), h.bit_depth,
                            colour_type_name(h.colour_type)));
  DecodedPng m = decode(bytes, path, true);
  if (m.channels != 3 || m.bit_depth != 8)
    throw core::Error(fmt::format("{}: PNG did not decode to 8-bit colour", path.string()));
  return RgbImage8{m.width, m.height, std::move(m.pixels)};
}

RawImage16 read_png_nyu_depth(const std::filesystem::path& path) {
  const RgbImage8 rgb = read_png_rgb8(path);
  RawImage16 out{rgb.width_px, rgb.height_px, {}};
  out.pixels.resize(static_cast<std::size_t>(rgb.width_px) * rgb.height_px);
  for (std::size_t i = 0; i < out.pixels.size(); ++i)
    out.pixels[i] = static_cast<std::uint16_t>((rgb.rgb[3 * i + 1] << 8) | rgb.rgb[3 * i + 2]);
  return out;
}

void write_png_gray16(const std::filesystem::path& path, const RawImage16& image) {
  if (image.pixels.size() != static_cast<std::size_t>(image.width_px) * image.height_px || image.pixels.empty())
    throw core::Error(fmt::format("{}: image buffer does not match {}x{}", path.string(), image.width_px, image.height_px));
  const cv::Mat m(image.height_px, image.width_px, CV_16UC1, const_cast<std::uint16_t*>(image.pixels.data()));
  write_encoded(path, m);
}

void write_png_rgb8(const std::filesystem::path& path, const RgbImage8& image) {
  if (image.rgb.size() != static_cast<std::size_t>(image.width_px) * image.height_px * 3 || image.rgb.empty())
    throw core::Error(fmt::format("{}: image buffer does not match {}x{}", path.string(), image.width_px, image.height_px));
  cv::Mat m(image.height_px, image.width_px, CV_8UC3);
  for (int v = 0; v < image.height_px; ++v)
    for (int u = 0; u < image.width_px; ++u) {
      const std::uint8_t* px = &image.rgb[(static_cast<std::size_t>(v) * image.width_px + u) * 3];
      m.at<cv::Vec3b>(v, u) = cv::Vec3b(px[2], px[1], px[0]);
    }
  write_encoded(path, m);
}

}  // namespace hf::datasets
