// The community text format: names, headers, CR CR LF line ends, NaN, one-line errors that name
// the file and the line, and the lift of its uvd rows to a PoseSet.
#include "datasets/community_format.hpp"

#include "datasets/core/error.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace hf::datasets {
namespace {

namespace fs = std::filesystem;

fs::path write_text(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (std::string("hf_datasets_") + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string error_of(const fs::path& p, int joints) {
  try {
    read_uvd_file(p, joints);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

TEST(CommunityFormat, NamesHeaderTrailingSpacesAndCrCrLf) {
  const fs::path p = write_text("names.txt", "2\r\n./CVAR/P1/000000_depth.png 1 2 3 4 5 6 \r\r\n"
                                             "./CVAR/P1/000001_depth.png 7 8 9 nan nan nan \r\r\n\n");
  const UvdTable t = read_uvd_file(p, 2);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.frame_names[0], "./CVAR/P1/000000_depth.png");
  EXPECT_EQ(t.frame(0)[5], 6.0);
  EXPECT_TRUE(std::isnan(t.frame(1)[3]));
  EXPECT_EQ(t.source_lines[1], 3);
}

TEST(CommunityFormat, PlainNumbersWithoutNames) {
  const fs::path p = write_text("plain.txt", "1.5 2 3e2\n-4 5 6\n");
  const UvdTable t = read_uvd_file(p, 1);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.frame_names[0], "");
  EXPECT_DOUBLE_EQ(t.frame(0)[2], 300.0);
  EXPECT_DOUBLE_EQ(t.frame(1)[0], -4.0);
}

TEST(CommunityFormat, AByteOrderMarkIsNotPartOfTheFirstNumber) {
  // Files saved by some Windows editors start with EF BB BF; before, the first field read "\xEF\xBB\xBF1.5",
  // not a number. The numbers are those of the same file without it.
  const fs::path p = write_text("bom.txt", "\xEF\xBB\xBF" "1.5 2 3e2\n-4 5 6\n");
  const UvdTable t = read_uvd_file(p, 1);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t.frame(0)[0], 1.5);
  EXPECT_DOUBLE_EQ(t.frame(1)[2], 6.0);
  // Named lines too: the mark does not become part of the first image name.
  const fs::path q = write_text("bom_names.txt", "\xEF\xBB\xBF" "image_0000.png 1 2 3\n");
  EXPECT_EQ(read_uvd_file(q, 1).frame_names[0], "image_0000.png");
}

TEST(CommunityFormat, WrongValueCountNamesFileAndLine) {
  const fs::path p = write_text("short.txt", "1 2 3 4 5 6\n1 2 3 4 5\n");
  const std::string msg = error_of(p, 2);
  EXPECT_NE(msg.find(p.string() + ":2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected 6 values"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

TEST(CommunityFormat, NonNumericValueNamesFileLineAndToken) {
  const fs::path p = write_text("bad.txt", "img.png 1 2 3\nimg2.png 1 x2 3\n");
  const std::string msg = error_of(p, 1);
  EXPECT_NE(msg.find(p.string() + ":2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'x2'"), std::string::npos) << msg;
}

TEST(CommunityFormat, HeaderCountMismatchAndEmptyFileAreErrors) {
  EXPECT_NE(error_of(write_text("hdr.txt", "3\n1 2 3\n"), 1).find("header says 3 frames"), std::string::npos);
  EXPECT_NE(error_of(write_text("empty.txt", "\n\n"), 1).find("no frames"), std::string::npos);
  EXPECT_NE(error_of(fs::temp_directory_path() / "hf_datasets_missing.txt", 1).find("cannot open"), std::string::npos);
}

TEST(CommunityFormat, WriteReadRoundTrip) {
  UvdTable t;
  t.joint_count = 2;
  t.frame_names = {"a/b.png", "a/c.png"};
  t.uvd = {160.25, 120, 350.125, 1e-3, 2, 3, 4, 5, 6, 7, 8, 0.1};
  t.source_lines = {1, 2};
  const fs::path p = fs::temp_directory_path() / "hf_datasets_roundtrip.txt";
  write_uvd_file(p, t);
  const UvdTable r = read_uvd_file(p, 2);
  EXPECT_EQ(r.frame_names, t.frame_names);
  EXPECT_EQ(r.uvd, t.uvd);  // shortest round-trip formatting: bit-exact
}

TEST(CommunityFormat, LiftsThroughTheCameraWithSequencesFromNames) {
  UvdTable t;
  t.joint_count = 2;
  t.frame_names = {"test_seq_1/image_0000.png", "image_0001.png"};
  t.uvd = {160, 120, 400, std::nan(""), 1, 2,  // frame 0: the centre pixel, then no prediction
           160, 120, 0, 160, 120, -5};         // frame 1: depths at and behind the camera
  t.source_lines = {1, 2};
  Camera c = icvl_camera();
  c.cx_px = 160;
  c.cy_px = 120;
  const PoseSet gt = pose_set_from_uvd(t, c, "two", "fallback", true);
  EXPECT_EQ(gt.joint_set, "two");
  EXPECT_EQ(gt.sequences, (std::vector<std::string>{"test_seq_1", "fallback"}));
  EXPECT_EQ(gt.frame_ids[1], "image_0001.png");
  ASSERT_TRUE(gt.is_valid(0, 0));
  EXPECT_EQ(gt.joint(0, 0), Eigen::Vector3d(0, 0, 400));
  EXPECT_FALSE(gt.is_valid(0, 1));
  EXPECT_FALSE(gt.is_valid(1, 0));  // ground truth: no reading lies at or behind the camera
  EXPECT_FALSE(gt.is_valid(1, 1));
  // A prediction at or behind the camera is not "a joint at the camera": it is an error ("nan" is the
  // format's "no prediction").
  t.source = "pred.txt";
  try {
    pose_set_from_uvd(t, c, "two", "fallback", false);
    ADD_FAILURE() << "a predicted depth of 0 was accepted";
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), "pred.txt:2: joint 0 d is 0 mm; a predicted depth must be in (0, 10000] mm (nan for no prediction)");
  }
  t.uvd = {160, 120, 400, std::nan(""), 1, 2, 160, 120, 300, 150, 110, 350};
  const PoseSet pred = pose_set_from_uvd(t, c, "two", "fallback", false);
  EXPECT_TRUE(pred.is_valid(1, 0));
  EXPECT_FALSE(pred.is_valid(0, 1));
}

TEST(CommunityFormat, JointsBeyondTheSensorsReachNameFileLineAndJoint) {
  EXPECT_EQ(error_of(write_text("far.txt", "1 2 300 4 5 1e300\n"), 2),
            (fs::temp_directory_path() / "hf_datasets_far.txt").string() + ":1: joint 1 d is 1e+300, outside at most 10000 mm");
  EXPECT_EQ(error_of(write_text("wide.txt", "img.png 1e30 2 300\n"), 1),
            (fs::temp_directory_path() / "hf_datasets_wide.txt").string() + ":1: joint 0 u is 1e+30, outside [-32768, 32768] px");
  EXPECT_EQ(read_uvd_file(write_text("missing.txt", "nan nan nan 1 2 300\n"), 2).size(), 1u);  // nan: no joint, not an error
}

}  // namespace
}  // namespace hf::datasets
