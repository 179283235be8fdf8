// The five loaders on their own layouts: the real files in ../shared/data where they exist, and
// fixtures written here in each exact format (images, joint_data.mat and the label files).
#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/error.hpp"
#include "datasets/dataset_registry.hpp"
#include "datasets/ground_truth.hpp"
#include "datasets/image_io.hpp"
#include "datasets/mat_file.hpp"
#include "tests/datasets/loader_fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include "tests/datasets/error_of.hpp"

#include <gtest/gtest.h>
#include <numeric>

namespace hf::datasets {

namespace fs = std::filesystem;

namespace {
using test::error_of;

// The line of a uvd label file for joints placed on a small grid around (cu, cv) at depth d.
std::string uvd_values(int joints, double cu, double cv, double d) {
  std::string s;
  for (int j = 0; j < joints; ++j) s += fmt::format(" {:.3f} {:.3f} {:.3f}", cu + (j % 4), cv + (j / 4), d + j * 0.5);
  return s;
}
}  // namespace

// ---- CVAR ----------------------------------------------------------------------------------------
TEST(CvarLoader, RealFoldersFrameCountsLabelsAndDepth) {
  if (!test::has_shared_data("cvar/P1/joint.txt")) GTEST_SKIP() << "no ../shared/data/cvar";
  const CvarDataset cvar(test::shared_data() / "cvar", CvarOptions{});
  EXPECT_EQ(cvar.folders(), (std::vector<std::string>{"P1", "P3", "P4", "P5"}));
  EXPECT_EQ(cvar.folder_frame_count("P1"), 329u);
  EXPECT_EQ(cvar.folder_frame_count("P3"), 348u);
  EXPECT_EQ(cvar.folder_frame_count("P4"), 381u);
  EXPECT_EQ(cvar.folder_frame_count("P5"), 371u);
  EXPECT_EQ(cvar.size(), 1429u);

  const Frame f = cvar.load(0);
  EXPECT_EQ(f.id, "P1/000000");
  EXPECT_EQ(f.depth.width(), 320);  // stored 321 wide
  EXPECT_EQ(f.depth.height(), 240);
  // Joint 0 of P1 frame 0 is "181.195 166.183 580.051" in joint.txt.
  const Eigen::Vector3d uvd = f.camera.xyz_to_uvd(Eigen::Vector3d(f.joints.xyz_mm.col(0)));
  EXPECT_NEAR(uvd.x(), 181.195, 1e-9);
  EXPECT_NEAR(uvd.y(), 166.183, 1e-9);
  EXPECT_NEAR(uvd.z(), 580.051, 1e-9);
  EXPECT_EQ(f.joints.valid_count(), 21);

  // Depth at the labelled joints lies within a few centimetres of the label depth: the median over
  // the 21 joints of a frame (single joints may be occluded), for one frame of each folder and, as
  // the median over every 25th frame, for the whole set. The surface is in front of the joint centres.
  auto median_gap_mm = [&](std::size_t i, bool signed_gap) {
    const Frame g = cvar.load(i);
    std::vector<double> gaps;
    for (int j = 0; j < g.joints.size(); ++j) {
      const Eigen::Vector3d p = g.camera.xyz_to_uvd(Eigen::Vector3d(g.joints.xyz_mm.col(j)));
      const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
      if (g.depth.valid(u, v)) gaps.push_back(signed_gap ? g.depth.depth_mm(u, v) - p.z() : std::abs(g.depth.depth_mm(u, v) - p.z()));
    }
    EXPECT_GE(gaps.size(), 15u) << g.id;
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    return gaps[gaps.size() / 2];
  };
  for (std::size_t i : {std::size_t{0}, std::size_t{329 + 121}, std::size_t{329 + 348 + 198}, std::size_t{1429 - 12}})
    EXPECT_LT(median_gap_mm(i, false), 20.0) << i;
  std::vector<double> medians, signed_medians;
  for (std::size_t i = 0; i < cvar.size(); i += 25) {
    medians.push_back(median_gap_mm(i, false));
    signed_medians.push_back(median_gap_mm(i, true));
  }
  std::nth_element(medians.begin(), medians.begin() + medians.size() / 2, medians.end());
  std::nth_element(signed_medians.begin(), signed_medians.begin() + signed_medians.size() / 2, signed_medians.end());
  EXPECT_LT(medians[medians.size() / 2], 20.0);
  EXPECT_LT(signed_medians[signed_medians.size() / 2], 0.0);
  // Annotations of the reference frames: P1 000008 is the first in subset_files.txt.
  EXPECT_TRUE(cvar.annotations(8).reference);
  EXPECT_EQ(cvar.annotations(8).visible_joints.front(), 20);
  EXPECT_FALSE(cvar.annotations(0).reference);
  ASSERT_TRUE(cvar.annotations(0).fingertip_visible.has_value());
}

TEST(CvarLoader, FoldsPartitionTheFramesAndReferenceSubset) {
  if (!test::has_shared_data("cvar/P1/joint.txt")) GTEST_SKIP() << "no ../shared/data/cvar";
  std::size_t tested = 0;
  for (int k = 0; k < 5; ++k) {
    CvarOptions o;
    o.split = "test";
    o.fold = k;
    o.labels_only = true;
    const CvarDataset test_fold(test::shared_data() / "cvar", o);
    o.split = "train";
    const CvarDataset train_fold(test::shared_data() / "cvar", o);
    EXPECT_EQ(test_fold.size() + train_fold.size(), 1429u);
    EXPECT_NEAR(static_cast<double>(test_fold.size()), 1429 / 5.0, 1.0);
    tested += test_fold.size();
  }
  EXPECT_EQ(tested, 1429u);
  CvarOptions r;
  r.subset = "reference";
  r.labels_only = true;
  EXPECT_EQ(CvarDataset(test::shared_data() / "cvar", r).size(), 32u + 34u + 33u + 21u);
}

TEST(CvarLoader, FixtureWith321WideImagesAndMissingImage) {
  test::TempDir dir("cvar_fixture");
  const Camera cam = cvar_camera();
  std::string joints = "2\n";
  for (int i = 0; i < 2; ++i) {
    joints += fmt::format("./CVAR/P2/{:06d}_depth.png{} \n", i, uvd_values(21, 150, 110, 500));
    test::write_depth_disc(dir / fmt::format("P2/{:06d}_depth.png", i), 321, 240, 151, 111, 500, 32001);
  }
  test::write_text(dir / "P2/joint.txt", joints);
  const CvarDataset d(dir.path(), CvarOptions{});
  ASSERT_EQ(d.size(), 2u);
  const Frame f = d.load(1);
  EXPECT_EQ(f.depth.width(), 320);
  EXPECT_EQ(f.depth.depth_mm(151, 111), 500.0f);
  EXPECT_FALSE(f.depth.valid(0, 0));  // 32001
  EXPECT_NEAR(f.joints.xyz_mm(2, 0), 500.0, 1e-9);
  const JointPositions canon = canonical_joints(f);
  EXPECT_EQ(canon.valid_count(), 21);
  EXPECT_EQ(canon.xyz_mm.col(canonical::kThumbTip), f.joints.xyz_mm.col(20));  // MSRA: thumb last
  fs::remove(dir / "P2/000001_depth.png");
  EXPECT_EQ(error_of([&] { d.load(1); }), (dir / "P2/000001_depth.png").string() + ": image is missing");
  RawImage16 eight{320, 240, std::vector<std::uint16_t>(320 * 240, 7)};
  write_png_rgb8(dir / "P2/000001_depth.png", RgbImage8{2, 2, std::vector<std::uint8_t>(12, 1)});
  EXPECT_EQ(error_of([&] { d.load(1); }),
            (dir / "P2/000001_depth.png").string() + ": PNG is 8-bit RGB, expected 16-bit grayscale depth");
}

// ---- ICVL ----------------------------------------------------------------------------------------
TEST(IcvlLoader, RealTestLabelsWithoutImages) {
  if (!test::has_shared_data("icvl/test_seq_1.txt")) GTEST_SKIP() << "no ../shared/data/icvl";
  DatasetOptions o;
  o.labels_only = true;
  const OpenedDataset d = open_dataset("icvl", test::shared_data() / "icvl", o);
  EXPECT_EQ(d.source->size(), 702u + 894u);
  o.subset = "test_seq_2";
  EXPECT_EQ(open_dataset("icvl", test::shared_data() / "icvl", o).source->size(), 894u);
  const Frame f = d.source->load(0);
  EXPECT_EQ(f.id, "test_seq_1/image_0000");
  EXPECT_TRUE(f.depth.empty());
  EXPECT_EQ(f.joints.valid_count(), 16);
  // Without labels-only the missing images are an error naming the first one.
  EXPECT_NE(error_of([&] { open_dataset("icvl", test::shared_data() / "icvl"); }).find("Testing/Depth/test_seq_1/image_0000.png"),
            std::string::npos);
}

TEST(IcvlLoader, FixtureTrainingOriginalAndRotatedCopiesAndBothInvalidValues) {
  test::TempDir dir("icvl_fixture");
  std::string labels;
  for (const char* folder : {"201403121135", "201403121140", "45", "135"}) {
    const std::string path = fmt::format("{}/image_0000.png", folder);
    labels += path + uvd_values(16, 160, 120, 400) + " \r\r\n";
    test::write_depth_disc(dir / "Training/Depth" / path, 320, 240, 160, 120, 400, 32001);
  }
  test::write_text(dir / "Training/labels.txt", labels);
  DatasetOptions o;
  o.split = "train";
  EXPECT_EQ(open_dataset("icvl", dir.path(), o).source->size(), 4u);
  o.subset = "original";
  const auto orig = open_dataset("icvl", dir.path(), o);
  ASSERT_EQ(orig.source->size(), 2u);
  o.subset = "rotated";
  const auto rot = open_dataset("icvl", dir.path(), o);
  ASSERT_EQ(rot.source->size(), 2u);
  EXPECT_EQ(rot.source->load(1).sequence, "135");
  const Frame f = orig.source->load(0);
  EXPECT_EQ(f.depth.width(), 320);
  EXPECT_EQ(f.depth.depth_mm(160, 120), 400.0f);
  EXPECT_FALSE(f.depth.valid(0, 0));
  // The palm and the uvd -> xyz lift with the published focal pair, no y flip.
  EXPECT_NEAR(f.joints.xyz_mm(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(f.joints.xyz_mm(1, 5), (121 - 120) * 402.5 / 240.96, 1e-9);
  // 0 is invalid too.
  RawImage16 zeros{320, 240, std::vector<std::uint16_t>(320 * 240, 0)};
  zeros.pixels[5] = 700;
  write_png_gray16(dir / "Training/Depth/201403121135/image_0000.png", zeros);
  EXPECT_EQ(orig.source->load(0).depth.valid_count(), 1u);
}

// ---- NYU -----------------------------------------------------------------------------------------
namespace {
void write_nyu_fixture(const fs::path& split_dir, int kinects, int frames, bool images, double xyz_offset_mm = 0) {
  const Camera cam = nyu_camera();
  std::vector<std::size_t> dims = {static_cast<std::size_t>(kinects), static_cast<std::size_t>(frames), 36, 3};
  const std::size_t n = dims[0] * dims[1] * 36 * 3;
  std::vector<double> uvd(n), xyz(n);
  for (int k = 0; k < kinects; ++k)
    for (int i = 0; i < frames; ++i)
      for (int j = 0; j < 36; ++j) {
        const Eigen::Vector3d p(300.0 + j + 10 * k, 230.0 + (j % 6), 800.0 + i);
        Eigen::Vector3d x = cam.uvd_to_xyz(p);
        if (i == frames - 1) x.x() += xyz_offset_mm;
        for (int c = 0; c < 3; ++c) {
          const std::size_t off = k + kinects * (i + static_cast<std::size_t>(frames) * (j + 36 * c));
          uvd[off] = p[c];
          xyz[off] = x[c];
        }
      }
  std::vector<std::string> names;
  for (int j = 0; j < 36; ++j) names.push_back(benchmark_joints("nyu").layout.joint_name(j));
  fs::create_directories(split_dir);
  write_mat_file(split_dir / "joint_data.mat",
                 {{"joint_names", {}, {}, names}, {"joint_uvd", dims, uvd, {}}, {"joint_xyz", dims, xyz, {}}});
  if (!images) return;
  for (int k = 1; k <= kinects; ++k)
    for (int i = 0; i < frames; ++i) {
      RgbImage8 img{640, 480, std::vector<std::uint8_t>(640 * 480 * 3)};
      for (std::size_t p = 0; p < 640 * 480; ++p) {
        const int d = (p % 640 < 320) ? 2001 : 800 + i;  // left half background
        img.rgb[3 * p] = 99;  // R unused
        img.rgb[3 * p + 1] = static_cast<std::uint8_t>(d >> 8);
        img.rgb[3 * p + 2] = static_cast<std::uint8_t>(d & 255);
      }
      write_png_rgb8(split_dir / fmt::format("depth_{}_{:07d}.png", k, i + 1), img);
    }
}
}  // namespace

TEST(NyuLoader, FixtureDepthLabelsKinectsAndJointSets) {
  test::TempDir dir("nyu_fixture");
  write_nyu_fixture(dir / "test", 3, 2, true);
  DatasetOptions o;
  const auto d = open_dataset("nyu", dir.path(), o);
  ASSERT_EQ(d.source->size(), 2u);
  const Frame f = d.source->load(1);
  EXPECT_EQ(f.id, "test/1_0000002");
  EXPECT_TRUE(f.camera.y_up);
  EXPECT_EQ(f.depth.width(), 640);
  EXPECT_FALSE(f.depth.valid(10, 10));
  EXPECT_EQ(f.depth.depth_mm(400, 10), 801.0f);
  EXPECT_EQ(f.depth.valid_count(), 320u * 480u);
  EXPECT_EQ(f.joints.size(), 36);
  const Eigen::Vector3d uvd0 = f.camera.xyz_to_uvd(Eigen::Vector3d(f.joints.xyz_mm.col(0)));
  EXPECT_NEAR((uvd0 - Eigen::Vector3d(300, 230, 801)).norm(), 0.0, 1e-9);
  EXPECT_GT(f.joints.xyz_mm(1, 0), 0.0);  // v = 230 is above cy = 240: y-up gives positive y
  o.nyu.kinect = 3;
  o.nyu.joint_set = "nyu14";
  o.nyu.joint_source = "uvd";
  const Frame g = open_dataset("nyu", dir.path(), o).source->load(0);
  EXPECT_EQ(g.joints.size(), 14);
  EXPECT_EQ(g.layout->name(), "nyu14");
  // nyu14 joint 13 is NYU joint 32 (PALM_3); kinect 3 shifts u by 20.
  EXPECT_NEAR(g.camera.xyz_to_uvd(Eigen::Vector3d(g.joints.xyz_mm.col(13))).x(), 300 + 32 + 20, 1e-9);
  EXPECT_EQ(canonical_joints(g).size(), 21);
}

TEST(NyuLoader, SubjectsCrossCheckAndBadLabels) {
  test::TempDir dir("nyu_subjects");
  write_nyu_fixture(dir / "test", 1, 2445, false);
  DatasetOptions o;
  o.labels_only = true;
  o.subset = "subject1";
  EXPECT_EQ(open_dataset("nyu", dir.path(), o).source->size(), 2440u);
  o.subset = "subject2";
  const auto s2 = open_dataset("nyu", dir.path(), o);
  EXPECT_EQ(s2.source->size(), 5u);
  EXPECT_EQ(s2.source->load(0).id, "test/1_0002441");
  o.nyu.kinect = 2;
  EXPECT_EQ(error_of([&] { open_dataset("nyu", dir.path(), o); }),
            (dir / "test/joint_data.mat").string() + ": variable 'joint_uvd' holds 1 kinects, kinect 2 was asked for");
  // joint_xyz that does not match joint_uvd is refused.
  test::TempDir bad("nyu_disagree");
  write_nyu_fixture(bad / "test", 1, 3, false, 40.0);
  DatasetOptions b;
  b.labels_only = true;
  EXPECT_EQ(error_of([&] { open_dataset("nyu", bad.path(), b); }),
            (bad / "test/joint_data.mat").string() +
                ": 'joint_xyz' and 'joint_uvd' disagree by 40.00 mm at frame 3 (tolerance 5 mm)");
  EXPECT_EQ(error_of([&] { open_dataset("nyu", bad.path()); }).find("depth_1_0000001.png: depth image of the first label is missing") !=
                std::string::npos,
            false);  // the label check comes first
}

// ---- Dexter1 -------------------------------------------------------------------------------------
TEST(Dexter1Loader, RealLabelsOnlyMirrorLayout) {
  if (!test::has_shared_data("dexter1/Pos3D/adbadd.txt")) GTEST_SKIP() << "no ../shared/data/dexter1";
  const auto d = open_dataset("dexter1", test::shared_data() / "dexter1");
  const auto& dex = dynamic_cast<const Dexter1Dataset&>(*d.source);
  EXPECT_TRUE(dex.labels_only());
  EXPECT_EQ(dex.sequences().size(), 7u);
  EXPECT_EQ(dex.size(), 425u + 395u + 536u + 515u + 341u + 508u + 441u);
  EXPECT_EQ(dex.sequence_frame_count("pinch"), 341u);
  const Frame f = d.source->load(15);
  EXPECT_EQ(f.id, "adbadd/00015");
  EXPECT_EQ(f.joints.valid[1], 0);
  EXPECT_EQ(f.joints.xyz_mm(0, 1), 0.0);
  EXPECT_NEAR(d.source->load(0).joints.xyz_mm(0, 0), 190.183, 1e-9);  // x mirrored
  EXPECT_GT(dex.missing_marker_count(), 300u);
}

TEST(Dexter1Loader, FixtureDepthTruncationAndMirroringVerifiedAgainstPos2D) {
  test::TempDir dir("dexter1_fixture");
  const Camera cam = dexter1_camera();
  std::string pos3d, pos2d;
  for (int i = 0; i < 4; ++i) {  // four labelled frames, three depth images
    for (int m = 0; m < 6; ++m) {
      const Eigen::Vector3d p(-40.0 + 15 * m, -20.0 + 4 * m + i, 380.0 + m);  // x-right pinhole frame
      if (i == 2 && m == 4) {
        pos3d += "3.2001e+007, 3.2001e+007, 3.2001e+007\n";
        pos2d += "3.2001e+007,3.2001e+007\n";
        continue;
      }
      pos3d += fmt::format("{}, {}, {}\n", -p.x(), p.y(), p.z());  // stored mirrored
      const Eigen::Vector3d uv = cam.xyz_to_uvd(p);
      pos2d += fmt::format("{:.3f},{:.3f}\n", uv.x(), uv.y());
    }
    if (i < 3) {
      pos3d += "\n";
      pos2d += "\n";
    }
    if (i < 3) test::write_depth_disc(dir / fmt::format("data/pinch/tof/depth/{:06d}.png", i), 320, 240, 160, 120, 380, 32001);
  }
  test::write_text(dir / "data/pinch/annotations/Pos3D.txt", pos3d);
  test::write_text(dir / "data/pinch/annotations/Pos2D.txt", pos2d);
  const auto d = open_dataset("dexter1", dir.path());
  const auto& dex = dynamic_cast<const Dexter1Dataset&>(*d.source);
  EXPECT_FALSE(dex.labels_only());
  EXPECT_EQ(dex.size(), 3u);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0], "pinch: 4 labelled frames but 3 depth images; truncated to 3");
  ASSERT_EQ(dex.projection_checks().size(), 1u);
  const Dexter1ProjectionCheck& c = dex.projection_checks()[0];
  EXPECT_TRUE(c.mirroring_confirmed());
  EXPECT_LT(c.mean_error_px, 0.01);
  EXPECT_GT(c.mean_error_other_px, 5.0);
  const Frame f = d.source->load(2);
  EXPECT_EQ(f.joints.valid[4], 0);
  EXPECT_EQ(f.depth.depth_mm(160, 120), 380.0f);
  EXPECT_FALSE(f.depth.valid(0, 0));
  // Loading without the mirror contradicts Pos2D, and says so.
  DatasetOptions o;
  o.dexter1.mirror_x = false;
  const auto wrong = open_dataset("dexter1", dir.path(), o);
  ASSERT_EQ(wrong.notes.size(), 2u);
  EXPECT_NE(wrong.notes[1].find("check mirror_x"), std::string::npos);
}

// ---- MSHD / image sequences ----------------------------------------------------------------------
TEST(ImageSequenceLoader, MshdPresetFixtureWithLabelsAndJoints) {
  test::TempDir dir("mshd_fixture");
  const Camera cam = kinect2_camera();
  for (const char* seq : {"fingerpaint_a", "fingerpaint_b"})
    for (int i : {2, 10, 1}) {  // numeric, not lexical, order
      fs::create_directories(dir / fmt::format("{}_depth", seq));
      fs::create_directories(dir / fmt::format("{}_labels", seq));
      RawImage16 depth{512, 424, std::vector<std::uint16_t>(512 * 424, 0)};
      depth.pixels[100 * 512 + 200] = static_cast<std::uint16_t>(6000 + i);  // 0.1 mm units
      write_png_gray16(dir / fmt::format("{0}_depth/{0}_depth_{1:04d}.png", seq, i), depth);
      RgbImage8 labels{512, 424, std::vector<std::uint8_t>(512 * 424 * 3, 255)};
      labels.rgb[3 * (100 * 512 + 200)] = 200;  // a hand colour that is not in the table
      labels.rgb[3 * (100 * 512 + 201)] = 0;
      labels.rgb[3 * (100 * 512 + 201) + 1] = 0;
      labels.rgb[3 * (100 * 512 + 201) + 2] = 0;
      write_png_rgb8(dir / fmt::format("{0}_labels/{0}_labels_{1:04d}.png", seq, i), labels);
    }
  std::string joints;
  for (int i = 0; i < 3; ++i) {
    joints += fmt::format("frame{}", i);
    for (int j = 0; j < 21; ++j) joints += fmt::format(" {} {} {}", j, -j, 600 + i);
    joints += "\n";
  }
  test::write_text(dir / "fingerpaint_a_joints.txt", joints);
  test::write_text(dir / "fingerpaint_b_joints.txt", joints);
  DatasetOptions o;
  o.image_sequence.joints_file = "{seq}_joints.txt";
  const auto d = open_dataset("mshd", dir.path(), o);
  const auto& seq = dynamic_cast<const ImageSequenceDataset&>(*d.source);
  EXPECT_EQ(seq.sequences(), (std::vector<std::string>{"fingerpaint_a", "fingerpaint_b"}));
  ASSERT_EQ(d.source->size(), 6u);
  const Frame f = d.source->load(2);
  EXPECT_EQ(f.id, "fingerpaint_a/0010");
  EXPECT_FLOAT_EQ(f.depth.depth_mm(200, 100), 601.0f);
  EXPECT_EQ(f.depth.valid_count(), 1u);
  ASSERT_TRUE(f.parts.has_value());
  EXPECT_EQ(f.parts->at(200, 100), 255);  // unmapped hand colour
  EXPECT_EQ(f.parts->at(201, 100), 17);   // black: not hand
  EXPECT_EQ(f.parts->at(0, 0), 17);       // white: not hand
  EXPECT_EQ(f.joints.valid_count(), 21);
  EXPECT_EQ(f.joints.xyz_mm(2, 20), 602.0);
  EXPECT_EQ(d.config["verified"], false);
  // A configured colour table and a joint file of the wrong length.
  o.image_sequence.label_colours.push_back({200, 255, 255, 4});
  EXPECT_EQ(open_dataset("mshd", dir.path(), o).source->load(0).parts->at(200, 100), 4);
  test::write_text(dir / "fingerpaint_b_joints.txt", joints.substr(0, joints.find('\n') + 1));
  EXPECT_EQ(error_of([&] { open_dataset("mshd", dir.path(), o); }),
            (dir / "fingerpaint_b_joints.txt").string() + ": 1 joint lines for 3 depth images of sequence 'fingerpaint_b'");
  test::write_text(dir / "fingerpaint_b_joints.txt", "x 1 2 3\n");
  EXPECT_EQ(error_of([&] { open_dataset("mshd", dir.path(), o); }),
            (dir / "fingerpaint_b_joints.txt").string() + ":1: expected 63 joint values (optionally after a name), found 4 values");
}

TEST(DatasetRegistry, UnknownNamesAndOptions) {
  EXPECT_EQ(error_of([] { open_dataset("msra", "/tmp"); }),
            "unknown dataset 'msra' (known: icvl, nyu, dexter1, cvar, mshd, image-sequence, pack, synthetic)");
  DatasetOptions o;
  o.split = "val";
  EXPECT_EQ(error_of([&] { open_dataset("icvl", "/tmp", o); }), "ICVL split 'val' is unknown (known: train, test)");
  EXPECT_EQ(error_of([] { open_dataset("cvar", "/nonexistent"); }), "/nonexistent: CVAR root is not a directory");
  EXPECT_EQ(error_of([] { open_dataset("pack", "/nonexistent.h5"); }).rfind("/nonexistent.h5", 0), 0u);
  EXPECT_EQ(error_of([] { dataset_entry("msra"); }), "unknown dataset 'msra' (known: icvl, nyu, dexter1, cvar, mshd, image-sequence, pack, synthetic)");
}

TEST(DatasetRegistry, OneRowPerNameWithTheLoadersCameraAndTheLabelJointSet) {
  for (const std::string& name : dataset_names()) EXPECT_EQ(dataset_entry(name).name, name);
  EXPECT_EQ(dataset_entry("icvl").camera->fx_px, icvl_camera().fx_px);
  EXPECT_EQ(dataset_entry("cvar").camera->name, CvarOptions{}.camera.name);
  EXPECT_EQ(dataset_entry("icvl").label_joint_set, "icvl");
  EXPECT_EQ(dataset_entry("nyu").label_joint_set, "nyu14");  // the 14 evaluation joints
  EXPECT_EQ(dataset_entry("cvar").label_joint_set, "cvar");
  EXPECT_EQ(dataset_entry("dexter1").label_joint_set, "dexter1");
  EXPECT_EQ(dataset_entry("mshd").label_joint_set, "mshd");  // 21 joints in the canonical order
  EXPECT_EQ(dataset_entry("image-sequence").label_joint_set, "");
  EXPECT_EQ(dataset_entry("synthetic").label_joint_set, "canonical");
  EXPECT_FALSE(dataset_entry("pack").camera);  // a pack's camera is in the file
  EXPECT_FALSE(dataset_entry("synthetic").camera);
}

TEST(GroundTruth, NeedsADatasetWithLabelFilesAndAPath) {
  EXPECT_EQ(error_of([] { load_ground_truth({"pack", {"/tmp"}, ""}); }),
            "dataset 'pack' has no community-format label joint set (ground truth is read for icvl, nyu, dexter1, cvar, mshd, synthetic)");
  EXPECT_EQ(error_of([] { load_ground_truth({"icvl", {}, ""}); }), "--gt: no ground truth given for dataset 'icvl'");
  EXPECT_EQ(error_of([] { load_ground_truth({"icvl", {"/nonexistent/gt.txt"}, ""}); }),
            "/nonexistent/gt.txt: no such file or folder (--gt)");
}

}  // namespace hf::datasets
