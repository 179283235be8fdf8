// MAT files through matio and PNG depth decoding: the real NYU files, fixtures and error paths.
#include "datasets/depth_png.hpp"

#include "datasets/core/error.hpp"
#include "datasets/image_io.hpp"
#include "datasets/mat_file.hpp"
#include "datasets/nyu_labels.hpp"
#include "tests/datasets/loader_fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <fmt/format.h>
#include "tests/datasets/error_of.hpp"

#include <gtest/gtest.h>

namespace hf::datasets {

namespace {
using test::error_of;

// An NYU-shaped [K, N, 36, 3] pair of label arrays, consistent through the camera.
std::vector<MatVariable> nyu_variables(int kinects, int frames, const Camera& cam) {
  std::vector<std::size_t> dims = {static_cast<std::size_t>(kinects), static_cast<std::size_t>(frames), 36, 3};
  const std::size_t n = dims[0] * dims[1] * 36 * 3;
  std::vector<double> uvd(n), xyz(n);
  for (int k = 0; k < kinects; ++k)
    for (int i = 0; i < frames; ++i)
      for (int j = 0; j < 36; ++j) {
        const Eigen::Vector3d p(300.0 + j + k, 200.0 + i % 50, 700.0 + 3 * j);
        const Eigen::Vector3d x = cam.uvd_to_xyz(p);
        for (int c = 0; c < 3; ++c) {
          const std::size_t off = k + kinects * (i + static_cast<std::size_t>(frames) * (j + 36 * c));
          uvd[off] = p[c];
          xyz[off] = x[c];
        }
      }
  std::vector<std::string> names;
  for (int j = 0; j < 36; ++j) names.push_back(fmt::format("J{}", j));
  return {{"joint_names", {}, {}, names}, {"joint_uvd", dims, uvd, {}}, {"joint_xyz", dims, xyz, {}}};
}
}  // namespace

TEST(MatFile, RealNyuPredictionsAre1x8252x36x3) {
  const auto path = test::shared_data() / "nyu/test_predictions.mat";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no ../shared/data/nyu";
  const MatFile mat(path);
  const MatArray a = mat.read_array("pred_joint_uvconf");
  EXPECT_EQ(a.dims, (std::vector<std::size_t>{1, 8252, 36, 3}));
  EXPECT_EQ(a.shape_string(), "1x8252x36x3");
  EXPECT_NEAR(a.data[0], 169.399, 5e-4);
  const std::vector<std::string> names = mat.read_strings("conv_joint_names");
  EXPECT_EQ(names.size(), 14u);
  EXPECT_FALSE(names[0].empty());
  EXPECT_EQ(error_of([&] { mat.read_array("joint_uvd"); }), path.string() + ": no variable 'joint_uvd'");
  EXPECT_EQ(error_of([&] { NyuLabels labels(path); }), path.string() + ": no variable 'joint_uvd'");
}

TEST(MatFile, CompressedNyuShapedRoundTrip) {
  test::TempDir dir("mat_roundtrip");
  const auto path = dir / "joint_data.mat";
  write_mat_file(path, nyu_variables(3, 7, nyu_camera()));
  EXPECT_FALSE(std::filesystem::exists(dir / "joint_data.mat.tmp"));
  const NyuLabels labels(path);
  EXPECT_EQ(labels.kinect_count(), 3);
  EXPECT_EQ(labels.frame_count(), 7u);
  EXPECT_EQ(labels.joint_names()[35], "J35");
  EXPECT_NEAR((labels.uvd(2, 4, 10) - Eigen::Vector3d(311, 204, 730)).norm(), 0.0, 1e-12);
  EXPECT_LT(labels.max_uvd_xyz_disagreement_mm(1, nyu_camera()), 1e-9);
  // Column-major layout, element (k, i, j, c) at k + K (i + N (j + J c)).
  const MatArray a = MatFile(path).read_array("joint_uvd");
  EXPECT_EQ(a.data[a.offset({1, 4, 10, 2})], 730.0);
  EXPECT_EQ(a.offset({1, 4, 10, 2}), 1 + 3 * (4 + 7 * (10 + 36 * 2)));
}

TEST(MatFile, WrongShapeMissingAndGarbageFilesAreOneLineErrors) {
  test::TempDir dir("mat_errors");
  auto vars = nyu_variables(1, 4, nyu_camera());
  vars[1].dims = {1, 4, 18, 6};  // same element count, wrong shape
  write_mat_file(dir / "bad_shape.mat", vars);
  EXPECT_EQ(error_of([&] { NyuLabels l(dir / "bad_shape.mat"); }),
            (dir / "bad_shape.mat").string() + ": variable 'joint_uvd' has shape 1x4x18x6, expected [kinects, frames, 36, 3]");
  EXPECT_EQ(error_of([&] { MatFile m(dir / "absent.mat"); }), (dir / "absent.mat").string() + ": cannot open (no such file)");
  test::write_text(dir / "garbage.mat", std::string(300, 'x'));
  EXPECT_EQ(error_of([&] { MatFile m(dir / "garbage.mat"); }).rfind((dir / "garbage.mat").string() + ": not a MAT file", 0), 0u);
  // A real MAT file cut short.
  write_mat_file(dir / "full.mat", nyu_variables(1, 40, nyu_camera()));
  std::ifstream in(dir / "full.mat", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  test::write_text(dir / "cut.mat", bytes.substr(0, bytes.size() / 2));
  const std::string cut = error_of([&] { NyuLabels l(dir / "cut.mat"); });
  EXPECT_EQ(cut.rfind((dir / "cut.mat").string(), 0), 0u) << "[" << cut << "]";
  EXPECT_EQ(cut.find('\n'), std::string::npos);
}

TEST(Png, RealNyuDepthFrameDecodes) {
  const auto path = test::shared_data() / "nyu/depth_1_0000001.png";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no ../shared/data/nyu";
  const RawImage16 raw = read_png_nyu_depth(path);
  EXPECT_EQ(raw.width_px, 640);
  EXPECT_EQ(raw.height_px, 480);
  EXPECT_EQ(std::count(raw.pixels.begin(), raw.pixels.end(), std::uint16_t{2001}), 187127);
  DepthEncoding e;
  e.packing = DepthPacking::kNyuRgb;
  e.invalid_raw = {2001};
  const DepthImage d = read_depth_png(path, e);
  EXPECT_EQ(d.depth_range_mm().first, 731.0f);
  EXPECT_EQ(d.size() - d.valid_count(), 187127u + static_cast<std::size_t>(std::count(raw.pixels.begin(), raw.pixels.end(), 0)));
  EXPECT_NE(error_of([&] { read_png_gray16(path); }).find("PNG is 8-bit RGB, expected 16-bit grayscale depth"),
            std::string::npos);
}

TEST(Png, OnlyOneExtraColumnIsCroppedAnyOtherSizeIsAnError) {
  test::TempDir dir("png_crop");
  write_png_gray16(dir / "one.png", RawImage16{5, 2, {1, 2, 3, 4, 0, 5, 6, 7, 8, 0}});
  write_png_gray16(dir / "twice.png", RawImage16{8, 2, std::vector<std::uint16_t>(16, 7)});
  DepthEncoding e;
  e.width_px = 4;
  e.height_px = 2;
  e.crop_extra_columns = true;
  const DepthImage d = read_depth_png(dir / "one.png", e);  // CVAR P1, P3: an all-zero last column
  EXPECT_EQ(d.width(), 4);
  EXPECT_EQ(d.depth_mm(3, 1), 8.0f);
  EXPECT_EQ(error_of([&] { read_depth_png(dir / "twice.png", e); }), (dir / "twice.png").string() + ": depth image is 8x2, expected 4x2");
}

TEST(Png, Gray16RoundTripAndBadFiles) {
  test::TempDir dir("png");
  RawImage16 img{5, 3, {0, 1, 2, 3, 4, 500, 600, 700, 800, 900, 32001, 65535, 12, 13, 14}};
  write_png_gray16(dir / "d.png", img);
  const RawImage16 back = read_png_gray16(dir / "d.png");
  EXPECT_EQ(back.width_px, 5);
  EXPECT_EQ(back.pixels, img.pixels);
  DepthEncoding e;
  e.invalid_raw = {32001};
  e.max_valid_mm = 60000;
  const DepthImage d = read_depth_png(dir / "d.png", e);
  EXPECT_FALSE(d.valid(0, 0));
  EXPECT_FALSE(d.valid(0, 2));  // 32001
  EXPECT_FALSE(d.valid(1, 2));  // beyond max_valid_mm
  EXPECT_EQ(d.depth_mm(0, 1), 500.0f);
  e.width_px = 6;
  e.height_px = 3;
  EXPECT_EQ(error_of([&] { read_depth_png(dir / "d.png", e); }), (dir / "d.png").string() + ": depth image is 5x3, expected 6x3");

  std::ifstream in(dir / "d.png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  test::write_text(dir / "cut.png", bytes.substr(0, bytes.size() - 20));
  EXPECT_EQ(error_of([&] { read_png_gray16(dir / "cut.png"); }),
            (dir / "cut.png").string() + ": PNG is truncated or corrupt (the file ends inside a chunk)");
  test::write_text(dir / "head.png", bytes.substr(0, 20));
  EXPECT_EQ(error_of([&] { read_png_gray16(dir / "head.png"); }),
            (dir / "head.png").string() + ": PNG is truncated or corrupt (no IHDR header)");
  test::write_text(dir / "text.png", "not an image");
  EXPECT_EQ(error_of([&] { read_png_gray16(dir / "text.png"); }), (dir / "text.png").string() + ": not a PNG file");
  EXPECT_EQ(error_of([&] { read_png_gray16(dir / "none.png"); }), (dir / "none.png").string() + ": image is missing");
  RgbImage8 rgb{2, 1, {10, 20, 30, 40, 50, 60}};
  write_png_rgb8(dir / "c.png", rgb);
  EXPECT_EQ(read_png_rgb8(dir / "c.png").rgb, rgb.rgb);
  EXPECT_EQ(read_png_nyu_depth(dir / "c.png").pixels, (std::vector<std::uint16_t>{(20 << 8) | 30, (50 << 8) | 60}));
  EXPECT_EQ(error_of([&] { read_png_rgb8(dir / "d.png"); }),
            (dir / "d.png").string() + ": PNG is 16-bit grayscale, expected 8-bit RGB");
}

}  // namespace hf::datasets
