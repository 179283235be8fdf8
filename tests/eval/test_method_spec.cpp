// hf-eval's command-line forms of frames and methods: "BEGIN:END" ranges and NAME=FILE[@BEGIN:END].
#include "datasets/core/error.hpp"

#include "eval/frame_range.hpp"
#include "eval/method_spec.hpp"

#include <gtest/gtest.h>

namespace hf::eval {
namespace {

TEST(FrameRange, ParseResolveAndErrors) {
  const FrameRangeSpec s = parse_frame_range("0:702", "--frames");
  EXPECT_EQ(resolve(s, 1596, "x"), (FrameRange{0, 702}));
  EXPECT_EQ(resolve(parse_frame_range("702:", "--frames"), 1596, "x"), (FrameRange{702, 1596}));
  EXPECT_THROW(parse_frame_range("702", "--frames"), core::Error);
  EXPECT_THROW(parse_frame_range("5:5", "--frames"), core::Error);
  EXPECT_THROW(resolve(parse_frame_range("0:2000", "--frames"), 1596, "x"), core::Error);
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
  EXPECT_THROW(parse_method_spec("noequals.txt"), core::Error);
  EXPECT_THROW(parse_method_spec("=file.txt"), core::Error);
}

}  // namespace
}  // namespace hf::eval
