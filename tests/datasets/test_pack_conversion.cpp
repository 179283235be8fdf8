// Loader -> HDF5 pack: the frames survive the round trip, identical input gives identical bytes, and a
// failing conversion leaves nothing behind; check_dataset and depth_statistics on the same fixture.
#include "datasets/dataset_check.hpp"

#include "datasets/core/error.hpp"
#include "datasets/dataset_config.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/dataset_registry.hpp"
#include "datasets/depth_statistics.hpp"
#include "datasets/pack_conversion.hpp"
#include "tests/datasets/loader_fixtures.hpp"

#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>

namespace hf::datasets {

namespace fs = std::filesystem;

namespace {
std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A CVAR-format folder P7 with `n` frames: a disc of depth under joint 0 of each frame.
void write_cvar(const fs::path& root, int n) {
  std::string joints = fmt::format("{}\n", n);
  for (int i = 0; i < n; ++i) {
    joints += fmt::format("./CVAR/P7/{:06d}_depth.png", i);
    for (int j = 0; j < 21; ++j) joints += fmt::format(" {} {} {}", 140 + j + i, 100 + j, 450 + j);
    joints += "\n";
    test::write_depth_disc(root / fmt::format("P7/{:06d}_depth.png", i), 320, 240, 140 + i, 100, 452, 32001);
  }
  test::write_text(root / "P7/joint.txt", joints);
}
}  // namespace

TEST(PackConversion, RoundTripIdenticalBytesAndChecks) {
  test::TempDir dir("pack_conversion");
  write_cvar(dir / "cvar", 5);
  const OpenedDataset d = open_dataset("cvar", dir / "cvar");
  const core::Provenance prov{"test", core::tool_version(), core::git_revision(), 0, d.config};
  PackConversionOptions o;
  o.batch_frames = 2;  // batches that do not divide the frame count
  const PackConversionReport r = convert_to_pack(*d.source, dir / "a.h5", prov, o);
  EXPECT_EQ(r.frames_written, 5u);
  convert_to_pack(*d.source, dir / "b.h5", prov, PackConversionOptions{});
  EXPECT_EQ(bytes_of(dir / "a.h5"), bytes_of(dir / "b.h5"));  // same input, same bytes, any batch size

  const OpenedDataset p = open_dataset("pack", dir / "a.h5");
  ASSERT_EQ(p.source->size(), 5u);
  EXPECT_EQ(p.source->layout().name(), "cvar");
  for (std::size_t i = 0; i < 5; ++i) {
    const Frame a = d.source->load(i), b = p.source->load(i);
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.sequence, "P7");
    EXPECT_EQ(b.depth.valid_count(), a.depth.valid_count());
    EXPECT_EQ(b.depth.depth_mm(140 + static_cast<int>(i), 100), 452.0f);
    EXPECT_LT((b.joints.xyz_mm - a.joints.xyz_mm).cwiseAbs().maxCoeff(), 1e-3);  // float32 storage
  }
  const DatasetPack& pack = dynamic_cast<const DatasetPack&>(*p.source);
  EXPECT_EQ(pack.header().provenance.config["dataset"], "cvar");

  const DatasetCheckReport c = check_dataset(*p.source);
  EXPECT_TRUE(c.ok());
  ASSERT_EQ(c.sequences.size(), 1u);
  EXPECT_EQ(c.sequences[0].joints_valid, 5u * 21u);
  EXPECT_GT(c.sequences[0].depth_samples, 0u);
  EXPECT_LE(c.sequences[0].median_depth_gap_mm, 20.0);
  const DepthStatistics s = depth_statistics(*p.source);
  EXPECT_EQ(s.frames_sampled, 5u);
  EXPECT_EQ(s.min_depth_mm, 452.0);
  EXPECT_EQ(s.max_depth_mm, 452.0);

  PackConversionOptions cyc;
  cyc.cycle_to = 12;
  convert_to_pack(*d.source, dir / "c.h5", prov, cyc);
  const DatasetPack cycled(dir / "c.h5");
  EXPECT_EQ(cycled.size(), 12u);
  EXPECT_EQ(cycled.load(11).id, "P7/000001#2");
}

TEST(PackConversion, FailuresLeaveNoFileAndChecksReportThem) {
  test::TempDir dir("pack_failure");
  write_cvar(dir / "cvar", 4);
  fs::remove(dir / "cvar/P7/000002_depth.png");
  const OpenedDataset d = open_dataset("cvar", dir / "cvar");
  const core::Provenance prov{"test", core::tool_version(), core::git_revision(), 0, d.config};
  try {
    convert_to_pack(*d.source, dir / "out.h5", prov);
    FAIL() << "conversion of a dataset with a missing image succeeded";
  } catch (const core::Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "cvar/P7/000002_depth.png").string() + ": image is missing");
  }
  EXPECT_FALSE(fs::exists(dir / "out.h5"));
  EXPECT_FALSE(fs::exists(dir / "out.h5.tmp"));
  const DatasetCheckReport c = check_dataset(*d.source);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.failure_count, 1u);
  ASSERT_EQ(c.failures.size(), 1u);
  EXPECT_NE(c.failures[0].find("000002_depth.png: image is missing"), std::string::npos);

  DatasetOptions lo;
  lo.labels_only = true;
  const OpenedDataset labels = open_dataset("cvar", dir / "cvar", lo);
  try {
    convert_to_pack(*labels.source, dir / "labels.h5", prov);
    FAIL() << "a labels-only source was packed";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no depth image"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir / "labels.h5"));
}

TEST(DatasetConfig, TomlSettingsAndErrors) {
  const DatasetConfig c = parse_dataset_config(R"(
dataset = "nyu"
root = "/data/nyu"
split = "test"
subset = "subject2"
camera = "nyu"
[nyu]
kinect = 2
joint_set = "nyu14"
[image_sequence]
depth_scale_mm = 1.0
invalid_raw = [0, 32001]
label_colours = [[255, 0, 0, 1], [0, 0, 0, 17]]
)", "hf-data.toml");
  EXPECT_EQ(c.dataset, "nyu");
  EXPECT_EQ(c.root, "/data/nyu");
  EXPECT_EQ(c.options.subset, "subject2");
  EXPECT_EQ(c.options.nyu.kinect, 2);
  EXPECT_EQ(c.options.nyu.joint_set, "nyu14");
  ASSERT_TRUE(c.options.camera.has_value());
  EXPECT_TRUE(c.options.camera->y_up);
  EXPECT_EQ(c.options.image_sequence.invalid_raw, (std::vector<std::uint16_t>{0, 32001}));
  EXPECT_EQ(c.options.image_sequence.label_colours.size(), 2u);
  EXPECT_EQ(c.options.image_sequence.label_colours[0].part, 1);
  auto error_of = [](const std::string& text) {
    try {
      parse_dataset_config(text, "c.toml");
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("[nyu]\nkinnect = 2\n"), "c.toml:2: setting 'nyu.kinnect' is not a known setting");
  EXPECT_EQ(error_of("[nyu]\nkinect = 4\n"), "c.toml:2: setting 'nyu.kinect' must be in [1, 3], not 4");
  EXPECT_EQ(error_of("labels_only = 1\n"), "c.toml:1: setting 'labels_only' must be true or false");
  EXPECT_EQ(error_of("dataset = \n").rfind("c.toml:1: ", 0), 0u);
}

}  // namespace hf::datasets
