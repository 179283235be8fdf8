// The community text format: names, headers, CR CR LF line ends, NaN, and one-line errors that
// name the file and the line.
#include "datasets/core/error.hpp"

#include "eval/community_format.hpp"
#include "eval/frame_range.hpp"
#include "eval/method_spec.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace hf::eval {
namespace {

namespace fs = std::filesystem;

fs::path write_text(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (std::string("hf_eval_") + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string error_of(const fs::path& p, int joints) {
  try {
    read_uvd_file(p, joints);
  } catch (const Error& e) {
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
  EXPECT_NE(error_of(fs::temp_directory_path() / "hf_eval_missing.txt", 1).find("cannot open"), std::string::npos);
}

TEST(CommunityFormat, WriteReadRoundTrip) {
  UvdTable t;
  t.joint_count = 2;
  t.frame_names = {"a/b.png", "a/c.png"};
  t.uvd = {160.25, 120, 350.125, 1e-3, 2, 3, 4, 5, 6, 7, 8, 0.1};
  t.source_lines = {1, 2};
  const fs::path p = fs::temp_directory_path() / "hf_eval_roundtrip.txt";
  write_uvd_file(p, t);
  const UvdTable r = read_uvd_file(p, 2);
  EXPECT_EQ(r.frame_names, t.frame_names);
  EXPECT_EQ(r.uvd, t.uvd);  // shortest round-trip formatting: bit-exact
}

TEST(FrameRange, ParseResolveAndErrors) {
  const FrameRangeSpec s = parse_frame_range("0:702", "--frames");
  EXPECT_EQ(resolve(s, 1596, "x"), (FrameRange{0, 702}));
  EXPECT_EQ(resolve(parse_frame_range("702:", "--frames"), 1596, "x"), (FrameRange{702, 1596}));
  EXPECT_THROW(parse_frame_range("702", "--frames"), Error);
  EXPECT_THROW(parse_frame_range("5:5", "--frames"), Error);
  EXPECT_THROW(resolve(parse_frame_range("0:2000", "--frames"), 1596, "x"), Error);
}

TEST(MethodSpec, NameFileAndOptionalRange) {
  const MethodSpec a = parse_method_spec("DeepPrior=results/CVWW15_ICVL_Prior.txt@0:702");
  EXPECT_EQ(a.name, "DeepPrior");
  EXPECT_EQ(a.file, "results/CVWW15_ICVL_Prior.txt");
  ASSERT_TRUE(a.frames);
  EXPECT_EQ(*a.frames->end, 702u);
  const MethodSpec b = parse_method_spec("mine=/tmp/x@home/pred.h5");  // '@' without a range stays in the path
  EXPECT_EQ(b.file, "/tmp/x@home/pred.h5");
  EXPECT_FALSE(b.frames);
  EXPECT_THROW(parse_method_spec("noequals.txt"), Error);
  EXPECT_THROW(parse_method_spec("=file.txt"), Error);
}

}  // namespace
}  // namespace hf::eval
