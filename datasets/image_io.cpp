#include "datasets/image_io.hpp"

#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "datasets/label_text.hpp"

#include <array>
#include <cstring>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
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

cv::Mat decode(const std::string& bytes, const std::filesystem::path& path) {
  const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  cv::Mat image;
  try {
    image = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw core::Error(fmt::format("{}: PNG cannot be decoded ({})", path.string(), e.what()));
  }
  if (image.empty()) throw core::Error(fmt::format("{}: PNG is truncated or corrupt", path.string()));
  return image;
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
  const cv::Mat m = decode(bytes, path);
  if (m.type() != CV_16UC1) throw core::Error(fmt::format("{}: PNG did not decode to 16-bit grayscale", path.string()));
  RawImage16 out{m.cols, m.rows, {}};
  out.pixels.resize(static_cast<std::size_t>(m.cols) * m.rows);
  for (int v = 0; v < m.rows; ++v) std::memcpy(&out.pixels[static_cast<std::size_t>(v) * m.cols], m.ptr<std::uint16_t>(v), m.cols * 2);
  return out;
}

RgbImage8 read_png_rgb8(const std::filesystem::path& path) {
  const std::string bytes = read_bytes(path);
  const PngHeader h = png_header(bytes, path);
  if (h.bit_depth != 8 || (h.colour_type != 2 && h.colour_type != 6 && h.colour_type != 3))
    throw core::Error(fmt::format("{}: PNG is {}-bit {}, expected 8-bit RGB", path.string(), h.bit_depth,
                            colour_type_name(h.colour_type)));
  const cv::Mat m = decode(bytes, path);
  if (m.depth() != CV_8U || (m.channels() != 3 && m.channels() != 4))
    throw core::Error(fmt::format("{}: PNG did not decode to 8-bit colour", path.string()));
  RgbImage8 out{m.cols, m.rows, {}};
  out.rgb.resize(static_cast<std::size_t>(m.cols) * m.rows * 3);
  const int c = m.channels();
  for (int v = 0; v < m.rows; ++v) {
    const std::uint8_t* row = m.ptr<std::uint8_t>(v);
    for (int u = 0; u < m.cols; ++u) {
      std::uint8_t* px = &out.rgb[(static_cast<std::size_t>(v) * m.cols + u) * 3];
      px[0] = row[u * c + 2];  // OpenCV decodes to BGR(A)
      px[1] = row[u * c + 1];
      px[2] = row[u * c + 0];
    }
  }
  return out;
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
