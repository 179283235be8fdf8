// Synthetic sequences (labeling/pose_sequence.hpp): smooth within a sequence, one hand shape per
// sequence, the leave-and-return segment renders no hand pixel while out, names and determinism.
#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"
#include "datasets/hand_parts.hpp"
#include "labeling/synth_config.hpp"
#include "labeling/synthetic_frames.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <omp.h>
#include <sstream>

namespace hf::labeling {
namespace {

SynthSettings sequences(std::size_t frames, std::size_t per_sequence, double exit_probability) {
  SynthSettings s;
  s.frames = frames;
  s.seed = 11;
  s.batch_frames = 8;
  s.sampler.uniform_fraction = 0;
  s.sampler.roll_range_deg = 30;
  s.sampler.pitch_range_deg = 20;
  s.sampler.yaw_range_deg = 30;
  s.sequence.frames_per_sequence = per_sequence;
  s.sequence.exit_probability = exit_probability;
  return s;
}

std::size_t hand_pixels(const datasets::Frame& f) {
  std::size_t n = 0;
  for (std::uint8_t l : f.parts->labels) n += l < datasets::kHandPartCount;
  return n;
}

double max_joint_step_mm(const datasets::Frame& a, const datasets::Frame& b) {
  return (a.joints.xyz_mm - b.joints.xyz_mm).colwise().norm().maxCoeff();
}

TEST(PoseSequence, JointsMoveSmoothlyWithinASequenceAndJumpBetweenSequences) {
  const SyntheticFrameGenerator seq(sequences(80, 40, 0.0));
  SynthSettings independent = sequences(80, 0, 0.0);
  const SyntheticFrameGenerator ind(independent);
  auto r = seq.make_renderer();
  double within_max = 0, within_sum = 0, independent_sum = 0;
  int within_n = 0;
  std::vector<datasets::Frame> frames, others;
  for (std::size_t i = 0; i < 80; ++i) {
    frames.push_back(seq.generate(i, *r).frame);
    others.push_back(ind.generate(i, *r).frame);
  }
  for (std::size_t i = 1; i < 80; ++i) {
    independent_sum += max_joint_step_mm(others[i - 1], others[i]);
    if (i == 40) continue;
    const double step = max_joint_step_mm(frames[i - 1], frames[i]);
    within_max = std::max(within_max, step);
    within_sum += step;
    ++within_n;
  }
  const double boundary = max_joint_step_mm(frames[39], frames[40]);
  // At 30 fps a step of 40 mm is 1.2 m/s at the fastest joint; the mean is a few mm.
  EXPECT_LT(within_max, 40.0);
  EXPECT_LT(within_sum / within_n, 12.0);
  EXPECT_GT(independent_sum / 79, 3 * within_sum / within_n) << "independent frames should jump";
  EXPECT_GT(boundary, within_sum / within_n) << "a new sequence starts from a new pose";
  EXPECT_EQ(frames[0].sequence, "synth-0000");
  EXPECT_EQ(frames[39].id, "synth-0000/00039");
  EXPECT_EQ(frames[40].sequence, "synth-0001");
  EXPECT_EQ(frames[40].id, "synth-0001/00000");
  EXPECT_EQ(others[3].sequence, "synth");
}

TEST(PoseSequence, OneHandShapePerSequence) {
  const SyntheticFrameGenerator gen(sequences(60, 30, 0.0));
  auto r = gen.make_renderer();
  const SyntheticFrame a = gen.generate(0, *r), b = gen.generate(29, *r), c = gen.generate(30, *r);
  EXPECT_EQ(a.pose.global_scale, b.pose.global_scale);
  EXPECT_EQ(a.pose.bone_length_scale, b.pose.bone_length_scale);
  EXPECT_NE(a.pose.global_scale, c.pose.global_scale);
  EXPECT_NE(a.pose.angles_rad, b.pose.angles_rad) << "the articulation should move";
}

TEST(PoseSequence, TheHandLeavesTheViewAndComesBack) {
  const SynthSettings s = sequences(100, 100, 1.0);
  const SyntheticFrameGenerator gen(s);
  const PoseSequencer sequencer(gen.kinematics(), hand::JointLimits::anatomical(),
                                PoseSampler(gen.kinematics(), hand::JointLimits::anatomical(), s.sampler, gen.camera()), s.sequence,
                                gen.camera());
  const ExitSegment exit = sequencer.exit_segment(s.seed, 0);
  ASSERT_TRUE(exit.present);
  const std::size_t T = static_cast<std::size_t>(s.sequence.exit_transition_frames), E = static_cast<std::size_t>(s.sequence.exit_frames);
  ASSERT_GE(exit.start, 25u);
  ASSERT_LE(exit.start + 2 * T + E, 100u);
  auto r = gen.make_renderer();
  EXPECT_GT(hand_pixels(gen.generate(exit.start - 1, *r).frame), 300u) << "in view before the exit";
  for (std::size_t t = exit.start + T - 1; t < exit.start + T + E; ++t) {
    const SyntheticFrame f = gen.generate(t, *r);
    EXPECT_EQ(hand_pixels(f.frame), 0u) << f.frame.id << " should be out of view";
    EXPECT_TRUE(f.frame.joints.xyz_mm.allFinite());
  }
  EXPECT_GT(hand_pixels(gen.generate(exit.start + 2 * T + E, *r).frame), 300u) << "back in view after it";
  // Out of view, the hand goes on moving: it comes back in another pose.
  const SyntheticFrame before = gen.generate(exit.start - 1, *r), after = gen.generate(exit.start + 2 * T + E, *r);
  EXPECT_NE(before.pose.angles_rad, after.pose.angles_rad);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(PoseSequence, SameBytesOnAnyThreadCountAndFramesIndependentOfTheSetSize) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto a = dir / ("hf_seq_1t_" + std::to_string(::getpid()) + ".h5"), b = dir / ("hf_seq_2t_" + std::to_string(::getpid()) + ".h5");
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  write_synthetic_pack(sequences(24, 10, 0.5), a, "test");
  omp_set_num_threads(2);
  write_synthetic_pack(sequences(24, 10, 0.5), b, "test");
  omp_set_num_threads(saved);
  EXPECT_TRUE(slurp(a) == slurp(b)) << "1-thread and 2-thread sequence packs differ";
  const datasets::DatasetPack pack(a);
  EXPECT_EQ(pack.load(23).sequence, "synth-0002");
  EXPECT_EQ(pack.header().provenance.config.at("sequence").at("frames_per_sequence"), 10);
  // Frame 23 of a 24-frame set is frame 23 of a 40-frame set.
  const SyntheticFrameGenerator longer(sequences(40, 10, 0.5));
  auto r = longer.make_renderer();
  const datasets::Frame f = longer.generate(23, *r).frame;
  EXPECT_LT((f.joints.xyz_mm - pack.load(23).joints.xyz_mm).cwiseAbs().maxCoeff(), 0.01);
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(PoseSequence, IndependentFramesRecordNoSequenceSettings) {
  EXPECT_FALSE(SynthSettings{}.to_json().contains("sequence"));
  EXPECT_TRUE(sequences(10, 5, 0).to_json().contains("sequence"));
}

TEST(PoseSequence, SettingsOutOfRangeNameTheKey) {
  const auto message = [](const std::string& toml) {
    try {
      parse_synth_config(toml, "cfg.toml");
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("[sequence]\nkeyframe_step = 0\n").find("sequence.keyframe_step"), std::string::npos);
  EXPECT_NE(message("[sequence]\nexit_probability = 1.5\n").find("sequence.exit_probability"), std::string::npos);
  EXPECT_NE(message("[sequence]\nframes_per_sequence = -1\n").find("sequence.frames_per_sequence"), std::string::npos);
  EXPECT_NE(message("[sequence]\nexit_frames = 0\n").find("sequence.exit_frames"), std::string::npos);
  SequenceSettings bad;
  bad.keyframe_interval = 0;
  EXPECT_THROW(bad.validate(), core::Error);
  EXPECT_NO_THROW(parse_synth_config("[sequence]\nframes_per_sequence = 120\nexit_probability = 0.5\n", "cfg.toml"));
}

}  // namespace
}  // namespace hf::labeling
