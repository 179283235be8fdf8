// Text label parsers: real files where they exist, exact-format fixtures and the error paths.
#include "datasets/cvar_labels.hpp"

#include "datasets/core/error.hpp"
#include "datasets/dexter1_labels.hpp"
#include "datasets/icvl_labels.hpp"
#include "datasets/label_text.hpp"
#include "tests/datasets/loader_fixtures.hpp"

#include "tests/datasets/error_of.hpp"

#include <gtest/gtest.h>
#include <map>

namespace hf::datasets {

namespace {
using test::error_of;
}  // namespace

TEST(LabelText, CrCrLfAndTrailingSpacesTokenizeLikeLf) {
  const auto a = tokenize_lines("a 1 2 \r\r\nb 3 4 \r\r\n");
  const auto b = tokenize_lines("a 1 2\nb 3 4");
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(a[i].tokens, b[i].tokens);
    EXPECT_EQ(a[i].line_number, b[i].line_number);
  }
  EXPECT_EQ(tokenize_lines("1, 2,3\n", true)[0].tokens.size(), 3u);
  EXPECT_DOUBLE_EQ(parse_number("3.2001e+007", "f", 1, "x"), 3.2001e7);
  EXPECT_EQ(error_of([] { parse_number("12a", "labels.txt", 7, "joint 3 u"); }),
            "labels.txt:7: joint 3 u is not a number ('12a')");
  EXPECT_NE(error_of([] { parse_number("nan", "f", 1, "x"); }), "");
  EXPECT_NE(error_of([] { read_text_file("/nonexistent/labels.txt"); }).find("/nonexistent/labels.txt: cannot open"),
            std::string::npos);
}

TEST(IcvlLabels, RealTestSequencesHave702And894Frames) {
  if (!test::has_shared_data("icvl/test_seq_1.txt")) GTEST_SKIP() << "no ../shared/data/icvl";
  const IcvlLabelFile s1 = read_icvl_labels(test::shared_data() / "icvl/test_seq_1.txt");
  const IcvlLabelFile s2 = read_icvl_labels(test::shared_data() / "icvl/test_seq_2.txt");
  EXPECT_EQ(s1.labels.size(), 702u);
  EXPECT_EQ(s2.labels.size(), 894u);
  EXPECT_EQ(s1.labels[0].image_path, "test_seq_1/image_0000.png");
  EXPECT_DOUBLE_EQ(s1.labels[0].uvd[0], 180.210);
  EXPECT_DOUBLE_EQ(s1.labels[0].uvd[2], 368.854);
  EXPECT_FALSE(icvl_is_rotated_copy(s1.labels[0].image_path));
}

TEST(IcvlLabels, WrongValueCountNamesFileAndLine) {
  std::string line = "201403121135/image_00001.png";
  for (int k = 0; k < 48; ++k) line += " 1.5";
  const std::string text = line + " \r\r\n" + line.substr(0, line.size() - 4) + "\r\r\n";
  EXPECT_EQ(error_of([&] { parse_icvl_labels(text, "Training/labels.txt"); }),
            "Training/labels.txt:2: expected an image path and 48 values, found 47 values");
  const IcvlLabelFile skipped = parse_icvl_labels(text, "Training/labels.txt", true);
  EXPECT_EQ(skipped.labels.size(), 1u);
  EXPECT_EQ(skipped.skipped_lines, std::vector<std::size_t>{2});
  EXPECT_TRUE(icvl_is_rotated_copy("0/image_00001.png"));
  EXPECT_TRUE(icvl_is_rotated_copy("135/image_00001.png"));
  EXPECT_FALSE(icvl_is_rotated_copy("201403121135/image_00001.png"));
}

TEST(Dexter1Labels, RealPos3DSequencesGiveTheirFrameCountsWithMissingMarkersInvalid) {
  if (!test::has_shared_data("dexter1/Pos3D/adbadd.txt")) GTEST_SKIP() << "no ../shared/data/dexter1";
  // Frame counts of the seven Pos3D files (six marker lines per frame).
  const std::map<std::string, std::size_t> frames = {{"adbadd", 425}, {"fingercount", 395}, {"fingerwave", 536},
                                                     {"flexex1", 515}, {"pinch", 341},      {"random", 508},
                                                     {"tigergrasp", 441}};
  for (const auto& [seq, count] : frames) {
    const Dexter1Markers m = read_dexter1_markers(test::shared_data() / "dexter1/Pos3D" / (seq + ".txt"), 3);
    EXPECT_EQ(m.frame_count(), count) << seq;
    EXPECT_GT(m.missing_count(), 0u) << seq;
    for (std::size_t i = 0; i < m.frame_count(); ++i)
      for (int k = 0; k < 6; ++k) {
        for (int c = 0; c < 3; ++c) ASSERT_LT(std::abs(m.values[i][3 * k + c]), 5000.0) << seq << " frame " << i;
        if (m.valid[i][k]) {
          ASSERT_GT(m.values[i][3 * k + 2], 0.0);
        }
      }
  }
  // adbadd: lines 107-109 are the missing index, middle and ring markers of frame 15.
  const Dexter1Markers a = read_dexter1_markers(test::shared_data() / "dexter1/Pos3D/adbadd.txt", 3);
  EXPECT_EQ(a.valid[15][0], 1);
  EXPECT_EQ(a.valid[15][1], 0);
  EXPECT_EQ(a.valid[15][3], 0);
  EXPECT_DOUBLE_EQ(a.values[0][0], -190.183);
}

TEST(Dexter1Labels, BlockStructureAndErrors) {
  const std::string frame = "1, 2, 3\n4,5,6\n7, 8, 9\n1, 1, 1\n2, 2, 2\n3.2001e+007, 3.2001e+007, 3.2001e+007\n";
  const Dexter1Markers m = parse_dexter1_markers(frame + "\n" + frame, "Pos3D.txt", 3);
  EXPECT_EQ(m.frame_count(), 2u);
  EXPECT_EQ(m.valid[1][5], 0);
  EXPECT_EQ(m.values[1][15], 0.0);  // never the sentinel
  EXPECT_EQ(parse_dexter1_markers(frame + frame, "Pos3D.txt", 3).frame_count(), 2u);  // no blank lines
  EXPECT_EQ(error_of([&] { parse_dexter1_markers(frame + "\n1, 2, 3\n", "Pos3D.txt", 3); }),
            "Pos3D.txt:8: frame 1 has 1 marker lines, expected 6");
  EXPECT_EQ(error_of([&] { parse_dexter1_markers("1, 2\n" + frame.substr(8), "Pos3D.txt", 3); }),
            "Pos3D.txt:1: expected 3 values, found 2");
  EXPECT_EQ(parse_dexter1_markers("10, 20\n11,21\n12, 22\n13, 23\n14, 24\n15, 25\n", "Pos2D.txt", 2).values[0][1], 20.0);
}

TEST(CvarLabels, RealJointFilesMatchTheirHeaders) {
  if (!test::has_shared_data("cvar/P1/joint.txt")) GTEST_SKIP() << "no ../shared/data/cvar";
  const std::map<std::string, std::size_t> frames = {{"P1", 329}, {"P3", 348}, {"P4", 381}, {"P5", 371}};
  for (const auto& [folder, count] : frames) {
    const auto p = test::shared_data() / "cvar" / folder;
    EXPECT_EQ(parse_cvar_joints(read_text_file(p / "joint.txt"), "joint.txt", folder).size(), count) << folder;
    const auto vis = parse_cvar_visibility(read_text_file(p / "vis.txt"), "vis.txt", folder);
    const auto subset = parse_cvar_subset(read_text_file(p / "subset_files.txt"), "subset_files.txt", folder);
    EXPECT_EQ(vis.size(), subset.size()) << folder;  // visibility is given for the reference frames
    EXPECT_FALSE(parse_cvar_zorder(read_text_file(p / "pb.txt"), "pb.txt", folder).empty());
    EXPECT_EQ(parse_cvar_fingertip_visibility(read_text_file(p / "visible_fingertips.txt"), "v.txt", folder).size(), count);
  }
  const auto p1 = parse_cvar_joints(read_text_file(test::shared_data() / "cvar/P1/joint.txt"), "joint.txt", "P1");
  EXPECT_EQ(p1[0].image_name, "000000_depth.png");
  EXPECT_DOUBLE_EQ(p1[0].uvd[0], 181.195);
  EXPECT_DOUBLE_EQ(p1[0].uvd[1], 166.183);
  EXPECT_DOUBLE_EQ(p1[0].uvd[2], 580.051);
  const auto z = parse_cvar_zorder(read_text_file(test::shared_data() / "cvar/P1/pb.txt"), "pb.txt", "P1");
  EXPECT_EQ(z[0].first, "000033_depth.png");
  EXPECT_EQ(z[0].second[0].joint_a, 0);
  EXPECT_EQ(z[0].second[0].joint_b, 13);
}

TEST(CvarLabels, JointsBeyondTheSensorsReachNameFileLineFrameAndJoint) {
  std::string line = "./CVAR/P1/000000_depth.png";
  for (int j = 0; j < kCvarJointCount - 1; ++j) line += " 160 120 300";
  EXPECT_EQ(parse_cvar_joints("1\n" + line + " 0 0 0\n", "joint.txt", "P1").size(), 1u);  // zeros: a missing joint
  EXPECT_EQ(error_of([&] { parse_cvar_joints("1\n" + line + " 160 120 1e300\n", "joint.txt", "P1"); }),
            "joint.txt:2: frame 000000_depth.png: joint 20 d is 1e+300, outside at most 10000 mm");
  EXPECT_EQ(error_of([&] { parse_cvar_joints("1\n" + line + " 1e30 120 300\n", "joint.txt", "P1"); }),
            "joint.txt:2: frame 000000_depth.png: joint 20 u is 1e+30, outside [-32768, 32768] px");
}

TEST(CvarLabels, FingertipVisibilityInFileOrderWithNamesAndLines) {
  const auto v = parse_cvar_fingertip_visibility("000000_depth.png 1 0 1 1 0\n\n./CVAR/P2/000001_depth.png 0 0 0 0 1\n",
                                                 "v.txt", "P2");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].image_name, "000000_depth.png");
  EXPECT_EQ(v[0].visible, (std::array<std::uint8_t, 5>{1, 0, 1, 1, 0}));  // pinky -> thumb, as written
  EXPECT_EQ(v[1].image_name, "000001_depth.png");
  EXPECT_EQ(v[1].line_number, 3u);
}

TEST(CvarLabels, HeaderCountPrefixAndValueErrors) {
  std::string row = "./CVAR/P2/000000_depth.png";
  for (int k = 0; k < 63; ++k) row += " 1.0";
  EXPECT_EQ(parse_cvar_joints("1\n" + row + " \n", "joint.txt", "P2").size(), 1u);
  EXPECT_EQ(error_of([&] { parse_cvar_joints("2\n" + row + "\n", "joint.txt", "P2"); }),
            "joint.txt:1: header says 2 frames but the file has 1 frame lines");
  EXPECT_EQ(error_of([&] { parse_cvar_joints("1\n" + row + "\n", "joint.txt", "P3"); }),
            "joint.txt:2: frame './CVAR/P2/000000_depth.png' belongs to folder 'P2', not 'P3'");
  EXPECT_EQ(error_of([&] { parse_cvar_joints("1\n" + row + " 2.0\n", "joint.txt", "P2"); }),
            "joint.txt:2: expected an image path and 63 values, found 64 values");
  EXPECT_EQ(error_of([&] { parse_cvar_joints("", "joint.txt", "P2"); }),
            "joint.txt: empty file (expected a frame-count header line)");
  EXPECT_EQ(error_of([] { parse_cvar_zorder("1\n./CVAR/P2/000000_depth.png 0 13 0 21\n", "pb.txt", "P2"); }),
            "pb.txt:2: joint index 21 is outside 0..20");
  EXPECT_EQ(error_of([] { parse_cvar_zorder("1\n./CVAR/P2/000000_depth.png 0 13 0 9\n", "pb.txt", "P2"); }),
            "pb.txt:2: z-order tuple (0, 13, 0, 9) does not reorder its own pair");
  EXPECT_EQ(error_of([] { parse_cvar_fingertip_visibility("000000_depth.png 1 1 2 1 1\n", "v.txt", "P2"); }),
            "v.txt:1: fingertip 2 flag is 2, not 0 or 1");
}

}  // namespace hf::datasets
