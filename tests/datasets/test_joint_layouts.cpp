#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/random_stream.hpp"

#include <gtest/gtest.h>

namespace hf::datasets {

namespace {
JointPositions random_joints(int n, unsigned seed) {
  core::FrameRandomStream rng(seed, 0);
  JointPositions p(n);
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(-100, 100), y = rng.uniform(-100, 100), z = 500 + rng.uniform(-100, 100);
    p.set(i, Eigen::Vector3d(x, y, z));
  }
  return p;
}
}  // namespace

TEST(JointLayouts, CanonicalOrder) {
  const JointLayout& c = canonical_layout();
  ASSERT_EQ(c.size(), 21);
  EXPECT_EQ(c.joint_name(0), "wrist");
  EXPECT_EQ(c.joint_name(canonical::kThumbTip), "thumb_tip");
  EXPECT_EQ(c.joint_name(canonical::kIndexMcp), "index_mcp");
  EXPECT_EQ(c.joint_name(canonical::kPinkyTip), "pinky_tip");
  EXPECT_EQ(c.parent(canonical::kIndexMcp), canonical::kWrist);
  EXPECT_EQ(c.parent(canonical::kIndexTip), canonical::kIndexDip);
}

TEST(JointLayouts, Sizes) {
  EXPECT_EQ(benchmark_joints("icvl").layout.size(), 16);
  EXPECT_EQ(benchmark_joints("nyu").layout.size(), 36);
  EXPECT_EQ(benchmark_joints("nyu14").layout.size(), 14);
  EXPECT_EQ(benchmark_joints("dexter1").layout.size(), 6);
  EXPECT_EQ(benchmark_joints("cvar").layout.size(), 21);
  EXPECT_EQ(benchmark_joints("mshd").layout.size(), 21);
  EXPECT_EQ(benchmark_joints("nyu14").layout.joint_name(13), "PALM_3");
  EXPECT_EQ(benchmark_joints("nyu14").layout.joint_name(0), "F1_KNU3_A");
}

TEST(JointLayouts, CvarAndMshdAreBijective) {
  for (const char* name : {"cvar", "mshd", "canonical"}) {
    const BenchmarkJoints& b = benchmark_joints(name);
    for (int i = 0; i < 21; ++i) {
      EXPECT_TRUE(b.to_canonical.is_copy(i)) << name << " " << i;
      EXPECT_TRUE(b.from_canonical.is_copy(i)) << name << " " << i;
    }
    const JointPositions p = random_joints(21, 7);
    const JointPositions back = b.from_canonical.apply(b.to_canonical.apply(p));
    EXPECT_NEAR((back.xyz_mm - p.xyz_mm).norm(), 0.0, 1e-9) << name;
    EXPECT_EQ(back.valid_count(), 21);
  }
  // MSRA order: joint 1 is the index MCP, joint 17 the thumb's first joint, 20 the thumb tip.
  const BenchmarkJoints& cvar = benchmark_joints("cvar");
  EXPECT_EQ(cvar.to_canonical.terms(canonical::kIndexMcp)[0].first, 1);
  EXPECT_EQ(cvar.to_canonical.terms(canonical::kThumbMcp)[0].first, 17);
  EXPECT_EQ(cvar.fingertips, (std::vector<int>{20, 4, 8, 12, 16}));
}

TEST(JointLayouts, IcvlRoundTripsThroughCanonical) {
  const BenchmarkJoints& icvl = benchmark_joints("icvl");
  const JointPositions p = random_joints(16, 3);
  const JointPositions canon = icvl.to_canonical.apply(p);
  // ICVL cannot give DIPs or the thumb CMC; the wrist comes from inverting the palm definition.
  EXPECT_FALSE(canon.valid[canonical::kIndexDip]);
  EXPECT_FALSE(canon.valid[canonical::kThumbMcp]);
  EXPECT_TRUE(canon.valid[canonical::kWrist]);
  const JointPositions back = icvl.from_canonical.apply(canon);
  EXPECT_EQ(back.valid_count(), 16);
  EXPECT_NEAR((back.xyz_mm - p.xyz_mm).norm(), 0.0, 1e-9);
}

TEST(JointLayouts, CanonicalRoundTripsThroughNyu36) {
  const BenchmarkJoints& nyu = benchmark_joints("nyu");
  const JointPositions p = random_joints(21, 11);
  const JointPositions n36 = nyu.from_canonical.apply(p);
  EXPECT_EQ(n36.valid_count(), 33);  // PALM_4..6 have no defined twin
  const JointPositions back = nyu.to_canonical.apply(n36);
  EXPECT_EQ(back.valid_count(), 21);
  EXPECT_NEAR((back.xyz_mm - p.xyz_mm).norm(), 0.0, 1e-9);
}

TEST(JointLayouts, PalmCentreDefinition) {
  const JointPositions p = random_joints(21, 5);
  const JointPositions icvl = benchmark_joints("icvl").from_canonical.apply(p);
  const Eigen::Vector3d expected =
      0.5 * p.xyz_mm.col(canonical::kWrist) +
      0.125 * (p.xyz_mm.col(canonical::kIndexMcp) + p.xyz_mm.col(canonical::kMiddleMcp) +
               p.xyz_mm.col(canonical::kRingMcp) + p.xyz_mm.col(canonical::kPinkyMcp));
  EXPECT_NEAR((icvl.xyz_mm.col(0) - expected).norm(), 0.0, 1e-9);
  const JointPositions nyu14 = benchmark_joints("nyu14").from_canonical.apply(p);
  EXPECT_NEAR((nyu14.xyz_mm.col(13) - expected).norm(), 0.0, 1e-9);
}

TEST(JointLayouts, InvalidSourceJointsPropagate) {
  JointPositions p = random_joints(21, 9);
  p.valid[canonical::kWrist] = 0;
  const JointPositions icvl = benchmark_joints("icvl").from_canonical.apply(p);
  EXPECT_FALSE(icvl.valid[0]);  // palm needs the wrist
  EXPECT_TRUE(icvl.valid[1]);
}

TEST(JointLayouts, Errors) {
  EXPECT_THROW(benchmark_joints("msra2"), core::Error);
  EXPECT_THROW(JointLayout("bad", {"a", "b"}, {1, 0}), core::Error);  // a cycle
  EXPECT_THROW(JointMapping("a", "b", 2, {{{0, 0.5}}}), core::Error);  // weights must sum to 1
  EXPECT_THROW(benchmark_joints("icvl").to_canonical.apply(JointPositions(21)), core::Error);
}

TEST(JointLayouts, MapBetweenBenchmarks) {
  const JointMapping m = map_between("cvar", "icvl");
  EXPECT_EQ(m.source_size(), 21);
  EXPECT_EQ(m.target_size(), 16);
  const JointPositions p = random_joints(21, 1);
  const JointPositions q = m.apply(p);
  EXPECT_EQ(q.valid_count(), 16);
  // ICVL index tip (joint 6) is CVAR joint 4.
  EXPECT_NEAR((q.xyz_mm.col(6) - p.xyz_mm.col(4)).norm(), 0.0, 1e-12);
}

}  // namespace hf::datasets
