// The runtime reader against the toolchain on the same frames: hf-predict's predictor for the
// model's kind (labels and joints) and forest::label_frame (the Eq. 4 posteriors), from the same
// HDF5 model the runtime file was exported from.
#include "datasets/dataset_pack.hpp"
#include "datasets/dataset_registry.hpp"
#include "eval/predict/predictor_registry.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/runtime/export/model_file_camera.hpp"
#include "models/runtime/handforge_runtime.hpp"
#include "toy_runtime_model.hpp"

#include <CLI/CLI.hpp>
#include <cstring>
#include <gtest/gtest.h>

namespace hf::runtime {

namespace fs = std::filesystem;

namespace {
// hf-predict's predictor for `model` with its command-line flags `args`.
std::unique_ptr<predict::Predictor> toolchain_predictor(const fs::path& model, std::vector<std::string> args) {
  auto factory = predict::predictor_family_for_model(model).make_factory();
  CLI::App flags;
  factory->add_flags(flags);
  std::reverse(args.begin(), args.end());
  flags.parse(args);
  return factory->create(model);
}

hfrt::Intrinsics intrinsics(const datasets::Camera& c) { return {c.fx_px, c.fy_px, c.cx_px, c.cy_px, c.y_up}; }

// The centre of the frame's valid joints, as hand_segmentation.cpp computes it.
std::optional<std::array<double, 3>> joint_centre(const datasets::Frame& f) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  int n = 0;
  for (int j = 0; j < f.joints.size(); ++j)
    if (f.joints.valid[j]) c += f.joints.xyz_mm.col(j), ++n;
  if (n == 0) return std::nullopt;
  c /= n;
  return std::array<double, 3>{c.x(), c.y(), c.z()};
}

struct Comparison {
  std::size_t frames = 0, hand_pixels = 0, valid_joints = 0;
  double max_joint_error_mm = 0;
};

// Compares the first `max_frames` frames of `frames` labelled by the toolchain and by the runtime;
// `prepare` may edit a frame first (joints for the segmentation radius, another camera).
template <typename Prepare>
Comparison compare_on_frames(const fs::path& model, const fs::path& runtime_file, const datasets::FrameSource& frames,
                             std::size_t max_frames, const ForestExportSettings& settings,
                             const std::vector<std::string>& predict_flags, Prepare&& prepare) {
  const auto predictor = toolchain_predictor(model, predict_flags);
  const forest::HandPartForest forest = forest::load_hand_part_forest(model);
  const forest::LabellingSettings labelling = effective_labelling(forest, settings);
  const hfrt::Model runtime = hfrt::Model::from_file(runtime_file.string());
  hfrt::Model scalar_runtime = runtime;
  scalar_runtime.set_vector_walk(false);
  Comparison out;
  for (std::size_t i = 0; i < std::min(max_frames, frames.size()); ++i) {
    datasets::Frame f = frames.load(i);
    prepare(f);
    SCOPED_TRACE("frame " + std::to_string(i));
    const predict::FramePrediction expected = predictor->predict(f, i);
    const forest::FrameLabelling eq4 = forest::label_frame(forest, f, labelling, i);
    const auto centre = joint_centre(f);
    const hfrt::Labelling got = runtime.label(f.depth.depth_mm().data(), f.depth.width(), f.depth.height(), intrinsics(f.camera),
                                              centre ? centre->data() : nullptr);
    EXPECT_EQ(got.pixel, expected.parts->pixel);
    // The scalar walk (any CPU) reaches the leaves the AVX-512 walk reaches.
    const hfrt::Labelling scalar = scalar_runtime.label(f.depth.depth_mm().data(), f.depth.width(), f.depth.height(),
                                                        intrinsics(f.camera), centre ? centre->data() : nullptr);
    EXPECT_EQ(scalar.posterior, got.posterior);
    EXPECT_EQ(got.labels, expected.parts->image.labels);  // bit for bit
    EXPECT_EQ(got.posterior.size(), eq4.posterior.size());
    if (got.posterior.size() == eq4.posterior.size()) {
      EXPECT_EQ(std::memcmp(got.posterior.data(), eq4.posterior.data(), got.posterior.size() * sizeof(float)), 0);
    }
    EXPECT_EQ(got.forest_label, eq4.forest_label);
    EXPECT_EQ(expected.joints.size(), hfrt::kJointCount);
    for (int j = 0; j < hfrt::kJointCount; ++j) {
      const hfrt::Joint& g = got.joints[static_cast<std::size_t>(j)];
      EXPECT_EQ(g.valid, expected.joints.valid[j] != 0) << "joint " << j;
      if (!g.valid || !expected.joints.valid[j]) continue;
      const Eigen::Vector3d d = Eigen::Vector3d(g.xyz_mm[0], g.xyz_mm[1], g.xyz_mm[2]) - expected.joints.xyz_mm.col(j);
      out.max_joint_error_mm = std::max(out.max_joint_error_mm, d.norm());
      ++out.valid_joints;
    }
    ++out.frames, out.hand_pixels += got.pixel.size();
  }
  return out;
}

struct RuntimeToyModel : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / "hf_runtime_toy";
  void TearDown() override { fs::remove_all(dir); }
};
}  // namespace

TEST_F(RuntimeToyModel, LabelsPosteriorsAndJointsEqualHfPredictOnTheTrainingCamera) {
  const testing::ToyRuntimeModel m = testing::write_toy_runtime_model(dir);
  const Comparison c = compare_on_frames(m.model, m.runtime, datasets::DatasetPack(m.pack), 4, {}, {}, [](datasets::Frame&) {});
  EXPECT_EQ(c.frames, 4u);
  EXPECT_GT(c.hand_pixels, 4u * 3 * 400);
  EXPECT_GT(c.valid_joints, 0u);
  EXPECT_LT(c.max_joint_error_mm, 1e-4);
}

TEST_F(RuntimeToyModel, PosteriorFilterAndSegmentationRadiusTravelInTheFile) {
  ForestExportSettings s;
  s.filter_radius_mm = 8, s.filter_depth_gate_mm = 12, s.segment_radius_mm = 150;
  s.mean_shift.bandwidth_mm = 25, s.mean_shift.min_probability = 0.3;
  const testing::ToyRuntimeModel m = testing::write_toy_runtime_model(dir, s);
  EXPECT_DOUBLE_EQ(hfrt::Model::from_file(m.runtime.string()).settings().segment_radius_mm, 150.0);
  // Joints around the palm rectangle, so that the radius keeps part of the frame.
  auto add_joints = [](datasets::Frame& f) {
    for (int v = 0; v < f.depth.height(); ++v)
      for (int u = 0; u < f.depth.width(); ++u)
        if (f.parts->at(u, v) == 0 && f.joints.valid_count() == 0) {
          const Eigen::Vector3d p = f.camera.uvd_to_xyz(Eigen::Vector3d(u + 10, v + 10, f.depth.depth_mm(u, v)));
          f.joints.set(0, p), f.joints.set(1, p + Eigen::Vector3d(30, -20, 40));
        }
  };
  const Comparison c = compare_on_frames(m.model, m.runtime, datasets::DatasetPack(m.pack), 4, s,
                                       {"--filter-radius-mm", "8", "--filter-depth-gate-mm", "12", "--segment-radius-mm", "150",
                                        "--bandwidth-mm", "25", "--min-probability", "0.3"},
                                       add_joints);
  EXPECT_EQ(c.frames, 4u);
  EXPECT_GT(c.hand_pixels, 0u);
  EXPECT_LT(c.hand_pixels, 4u * 3 * 1600);  // the radius left pixels out
  EXPECT_LT(c.max_joint_error_mm, 1e-4);
}

TEST_F(RuntimeToyModel, UnsignedAndFloatDepthGiveTheSameLabelsForWholeMillimetres) {
  const testing::ToyRuntimeModel m = testing::write_toy_runtime_model(dir);
  const hfrt::Model runtime = hfrt::Model::from_file(m.runtime.string());
  const datasets::Frame f = datasets::DatasetPack(m.pack).load(0);
  std::vector<std::uint16_t> u16(f.depth.size());
  std::vector<float> f32(f.depth.size());
  for (std::size_t p = 0; p < u16.size(); ++p) u16[p] = static_cast<std::uint16_t>(std::lround(f.depth.depth_mm()[p])), f32[p] = u16[p];
  const hfrt::Intrinsics c = intrinsics(f.camera);
  const hfrt::Labelling a = runtime.label(u16.data(), f.depth.width(), f.depth.height(), c);
  const hfrt::Labelling b = runtime.label(f32.data(), f.depth.width(), f.depth.height(), c);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.posterior, b.posterior);
  EXPECT_GT(a.pixel.size(), 0u);
}

TEST_F(RuntimeToyModel, AnotherCameraRescalesTheProbesAsTheToolchain) {
  const testing::ToyRuntimeModel m = testing::write_toy_runtime_model(dir);
  if (!model_training_camera(m.model))
    GTEST_SKIP() << "the model file records no /training_camera yet (format version 1): this runs once the forest records "
                    "its training camera (branch camera, issue 9)";
  EXPECT_TRUE(hfrt::Model::from_file(m.runtime.string()).training_camera().present);
  // The toy frames seen through a longer lens: same depths, focal lengths 1.3x and 0.9x.
  const Comparison c = compare_on_frames(m.model, m.runtime, datasets::DatasetPack(m.pack), 4, {}, {}, [](datasets::Frame& f) {
    f.camera.fx_px *= 1.3, f.camera.fy_px *= 0.9;
  });
  EXPECT_EQ(c.frames, 4u);
  EXPECT_LT(c.max_joint_error_mm, 1e-4);
}

TEST_F(RuntimeToyModel, RealCvarFramesWithFilterAndRadiusEqualHfPredict) {
  const fs::path cvar = fs::path(HANDFORGE_SHARED_DATA) / "cvar";
  if (!fs::exists(cvar / "P1")) GTEST_SKIP() << "no shared CVAR data";
  // The toy forest on real frames: clutter, sensor holes and whole-millimetre depths exercise
  // every stage's arithmetic, whatever the forest's accuracy there.
  ForestExportSettings s;
  s.filter_radius_mm = 10, s.segment_radius_mm = 150;
  const testing::ToyRuntimeModel m = testing::write_toy_runtime_model(dir, s);
  datasets::DatasetOptions options;
  options.sequences = {"P1"};
  const datasets::OpenedDataset data = datasets::open_dataset("cvar", cvar, options);
  const Comparison c = compare_on_frames(m.model, m.runtime, *data.source, 6, s,
                                         {"--filter-radius-mm", "10", "--segment-radius-mm", "150"}, [](datasets::Frame&) {});
  EXPECT_EQ(c.frames, 6u);
  EXPECT_GT(c.hand_pixels, 6u * 500);
  EXPECT_GT(c.valid_joints, 0u);
  EXPECT_LT(c.max_joint_error_mm, 1e-4);
}

}  // namespace hf::runtime
