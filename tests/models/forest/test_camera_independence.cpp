// Issue 13's first acceptance point: one forest, the same poses rendered on two cameras, the same
// mean per-class accuracy within 2 points. Before the probes were rescaled to the frame's camera
// the demo forest scored 80.3 % on ICVL (fx 241 px) and 41.5 % on Kinect v2 (fx 365 px). The second
// camera is Kinect v2, not NYU: the synthesis places a hand on a y-up camera (NYU's) with its
// lateral axis flipped (labeling/hand_placement.cpp, facing_camera_rotation), so the NYU renders of
// a seed do not show the ICVL renders' poses (models/forest/hand_parts/README.md).
#include "datasets/benchmark_layouts.hpp"
#include "eval/confusion_matrix.hpp"
#include "labeling/synthetic_frames.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/hand_part_forest_trainer.hpp"

#include <cstdio>
#include <gtest/gtest.h>

namespace hf::forest {

namespace {
class FrameList final : public datasets::FrameSource {
 public:
  FrameList(std::vector<datasets::Frame> frames, datasets::Camera camera) : frames_(std::move(frames)), camera_(std::move(camera)) {}
  std::size_t size() const override { return frames_.size(); }
  datasets::Frame load(std::size_t i) const override { return frames_[i]; }
  const datasets::JointLayout& layout() const override { return datasets::canonical_layout(); }
  datasets::Camera camera() const override { return camera_; }
  std::string name() const override { return "synthetic " + camera_.name; }

 private:
  std::vector<datasets::Frame> frames_;
  datasets::Camera camera_;
};

// The demo's pose distribution (train/configs/synth_demo.toml) with the distance range and the
// sensor noise fixed, so that the camera is all that differs between two renders of a seed.
FrameList render(const std::string& camera, std::size_t frames, std::uint64_t seed) {
  labeling::SynthSettings s;
  s.camera = camera, s.frames = frames, s.seed = seed;
  s.sampler.uniform_fraction = 0.0, s.sampler.natural_fraction = 0.5, s.sampler.gesture_fraction = 0.5;
  s.sampler.roll_range_deg = 30.0, s.sampler.pitch_range_deg = 20.0, s.sampler.yaw_range_deg = 30.0;
  s.sampler.distance_min_mm = 300.0, s.sampler.distance_max_mm = 450.0;
  s.noise.model = "tof";
  const labeling::SyntheticFrameGenerator gen(s);
  std::vector<datasets::Frame> out;
  gen.generate_all([&](labeling::SyntheticFrame&& f) { out.push_back(std::move(f.frame)); });
  return FrameList(std::move(out), gen.camera());
}

double mean_class_accuracy(const HandPartForest& forest, const datasets::FrameSource& frames) {
  eval::ConfusionMatrix m(forest.class_count());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const datasets::Frame f = frames.load(i);
    const FrameLabelling l = label_frame(forest, f, {}, i);
    for (std::size_t k = 0; k < l.pixel.size(); ++k) m.add(f.parts->labels[l.pixel[k]], l.label[k]);
  }
  return 100.0 * m.mean_class_accuracy();
}
}  // namespace

TEST(CameraIndependence, OneForestLabelsTheSamePosesOnTheIcvlAndKinect2CamerasEquallyWell) {
  RdfSettings s;
  s.trees = 4, s.max_depth = 16, s.candidate_features = 100;
  s.pixels_per_image = 200, s.class_stratified = true, s.balance_classes = true;
  s.offset_radius_px_m = 27.5, s.unary_fraction = 0.5;
  s.seed = 1;
  const FrameList train = render("icvl", 400, 1);
  const HandPartForest forest = train_hand_part_forest(build_pixel_training_set(train, s.pixel_sampling(), s.seed), s);
  ASSERT_EQ(forest.training_camera->name, "icvl");
  const double icvl = mean_class_accuracy(forest, render("icvl", 60, 2));
  const FrameList kinect2_frames = render("kinect2", 60, 2);
  const double kinect2 = mean_class_accuracy(forest, kinect2_frames);
  // The same trees with the ratios forced to 1: the probes of before, in ICVL pixels.
  HandPartForest unscaled = forest;
  unscaled.training_camera.reset();
  const double kinect2_unscaled = mean_class_accuracy(unscaled, kinect2_frames);
  std::printf("mean per-class accuracy: icvl %.1f %%, kinect2 %.1f %% (probes not rescaled: %.1f %%)\n", icvl, kinect2,
              kinect2_unscaled);
  EXPECT_GT(icvl, 40.0);  // a forest that learned the parts, not chance (1/17)
  EXPECT_NEAR(kinect2, icvl, 2.0);
  EXPECT_LT(kinect2_unscaled, icvl - 5.0);  // the test does see a camera the forest was not rescaled to
}

}  // namespace hf::forest
