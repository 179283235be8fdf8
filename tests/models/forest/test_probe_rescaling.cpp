// The probes of a hand-part forest rescaled from its training camera to a frame's camera
// (models/forest/hand_parts/probe_ratios.hpp): the ratios, the walks on another camera, the
// training camera bit for bit as before, per-frame normalisation in training.
#include "datasets/benchmark_layouts.hpp"
#include "datasets/dataset_pack.hpp"
#include "models/forest/hand_parts/depth_probe_block.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/hand_part_forest_trainer.hpp"
#include "models/forest/hand_parts/hand_part_training_context.hpp"
#include "toy_hand_pack.hpp"

#include <bit>
#include <gtest/gtest.h>

namespace hf::forest {

namespace fs = std::filesystem;

namespace {

struct ToyPack {
  fs::path path;
  explicit ToyPack(const char* name, int frames, std::uint64_t seed) : path(fs::temp_directory_path() / name) {
    testing::write_toy_hand_pack(path, frames, seed);
  }
  ~ToyPack() { fs::remove(path); }
};

datasets::Camera scaled_camera(double fx_factor, double fy_factor) {
  datasets::Camera c = datasets::icvl_camera();
  c.fx_px *= fx_factor, c.fy_px *= fy_factor;
  c.name = "scaled";
  return c;
}

// The frames of a pack, odd frames claiming another camera (the source's camera stays the pack's).
class MixedCameraSource final : public datasets::FrameSource {
 public:
  MixedCameraSource(const datasets::FrameSource& frames, datasets::Camera odd) : frames_(frames), odd_(std::move(odd)) {}
  std::size_t size() const override { return frames_.size(); }
  datasets::Frame load(std::size_t i) const override {
    datasets::Frame f = frames_.load(i);
    if (i % 2 == 1) f.camera = odd_;
    return f;
  }
  const datasets::JointLayout& layout() const override { return frames_.layout(); }
  datasets::Camera camera() const override { return frames_.camera(); }
  std::string name() const override { return "mixed"; }

 private:
  const datasets::FrameSource& frames_;
  datasets::Camera odd_;
};

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }
}  // namespace

TEST(ProbeRatios, AreTheFocalLengthRatiosPerAxisRoundedOnceToFloat) {
  const datasets::Camera icvl = datasets::icvl_camera(), nyu = datasets::nyu_camera();
  EXPECT_EQ(probe_ratios(icvl, icvl), (ProbeRatios{1.0f, 1.0f}));
  const ProbeRatios r = probe_ratios(nyu, icvl);
  EXPECT_EQ(bits(r.x), bits(static_cast<float>(588.036865 / 240.99)));
  EXPECT_EQ(bits(r.y), bits(static_cast<float>(587.075073 / 240.96)));
  EXPECT_NE(r.x, r.y);  // NYU and ICVL differ in fx / fy: the axes are scaled apart
  EXPECT_EQ(probe_ratios(scaled_camera(2, 0.5), icvl), (ProbeRatios{2.0f, 0.5f}));
}

TEST(DepthDifferenceFeature, ProbesLandRatioTimesFartherOnEachAxis) {
  // 1 px·m at 500 mm is 2 px on the training camera; with ratios (2, 3) it is 4 px across and 6 down.
  datasets::DepthImage d(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) d.set(x, y, 500.0f + static_cast<float>(10 * x + 100 * y));
  const ProbeImage same(d, {}, 10000, ProbeRatios{}), wide(d, {}, 10000, ProbeRatios{2.0f, 3.0f});
  const DepthDifferenceFeature across{1.0f, 0.0f, 0.0f, 0.0f}, down{0.0f, 1.0f, 0.0f, 0.0f};
  // F = I(x + offset) - I(x) at (1, 1) of depth 610 mm: scale 1000 / 610, offsets round(1.64) = 2 ...
  const float d11 = same.at(1, 1);
  EXPECT_FLOAT_EQ(depth_difference_mm(across, same, 1, 1, d11), 20.0f);  // 2 px across
  EXPECT_FLOAT_EQ(depth_difference_mm(across, wide, 1, 1, d11), 30.0f);  // round(3.28) = 3 px across
  EXPECT_FLOAT_EQ(depth_difference_mm(down, same, 1, 1, d11), 200.0f);   // 2 px down
  EXPECT_FLOAT_EQ(depth_difference_mm(down, wide, 1, 1, d11), 500.0f);   // round(4.92) = 5 px down
  const ProbeScale s = probe_scale(d11, wide.ratios());
  EXPECT_EQ(bits(s.x), bits((1000.0f / d11) * 2.0f));
  EXPECT_EQ(bits(s.y), bits((1000.0f / d11) * 3.0f));
}

TEST(HandPartForest, EveryWalkAgreesOnAnotherCamera) {
  // The NYU ratios (2.44 across, 2.44 down but not the same float) on the toy frames: the lockstep
  // walk, the scalar pool, one pixel at a time and Eq. (1) node by node reach the same leaves, and
  // the vector probe block gives the scalar feature bit for bit.
  const ToyPack train("hf_rescale_train.h5", 12, 1), test("hf_rescale_test.h5", 2, 2);
  const datasets::DatasetPack train_pack(train.path), test_pack(test.path);
  RdfSettings s = testing::toy_rdf_settings();
  s.trees = 3, s.max_depth = 16;
  const HandPartForest forest = train_hand_part_forest(build_pixel_training_set(train_pack, s.pixel_sampling(), s.seed), s);
  HandPartForest pooled = forest;
  pooled.prepare_inference(false);
  const datasets::Frame f = test_pack.load(0);
  const ProbeRatios nyu = probe_ratios(datasets::nyu_camera(), datasets::icvl_camera());
  const ProbeImage im(f.depth, {}, 10000, nyu);
  std::vector<std::uint16_t> xs, ys;
  for (int y = 0; y < f.depth.height(); ++y)
    for (int x = 0; x < f.depth.width(); ++x)
      if (im.foreground(x, y)) xs.push_back(static_cast<std::uint16_t>(x)), ys.push_back(static_cast<std::uint16_t>(y));
  ASSERT_GT(xs.size(), 1000u);
  const std::size_t C = static_cast<std::size_t>(forest.class_count()), n = xs.size();
  std::vector<float> lockstep(n * C), pool(n * C), one(C);
  forest.posteriors(im, xs.data(), ys.data(), n, lockstep.data());
  pooled.posteriors(im, xs.data(), ys.data(), n, pool.data());
  std::size_t moved = 0;  // pixels whose leaf differs from the training camera's: the ratios did act
  const ProbeImage unscaled(f.depth, {}, 10000, ProbeRatios{});
  for (std::size_t i = 0; i < n; ++i) {
    forest.posterior(im, xs[i], ys[i], one.data());
    for (std::size_t c = 0; c < C; ++c) {
      ASSERT_EQ(bits(lockstep[i * C + c]), bits(one[c])) << "pixel " << i;
      ASSERT_EQ(bits(pool[i * C + c]), bits(one[c])) << "pixel " << i;
    }
    const float d = im.at(xs[i], ys[i]);
    for (std::size_t t = 0; t < forest.trees.size(); ++t) {
      const std::int32_t leaf = forest.trees[t].find_leaf(
          [&](const DepthDifferenceFeature& g) { return depth_difference_mm(g, im, xs[i], ys[i], d); });
      ASSERT_EQ(forest.leaf_at(t, im, xs[i], ys[i]), forest.leaf_offset[t] + leaf);
      moved += forest.leaf_at(t, im, xs[i], ys[i]) != forest.leaf_at(t, unscaled, xs[i], ys[i]);
    }
  }
  EXPECT_GT(moved, n / 10);
  core::RandomStream rng(3);
  DepthProbeBlock block;
  for (std::size_t i = 0; i < 37; ++i) block.push(im, xs[i * 31], ys[i * 31]);
  std::vector<float> vec(37), ref(37);
  for (int k = 0; k < 40; ++k) {
    const DepthDifferenceFeature g = draw_depth_difference_feature(rng, k < 20 ? 8.0 : 60.0, 0.5);
    depth_differences(g, block, vec.data());
    depth_differences_portable(g, block, ref.data());
    for (std::size_t i = 0; i < 37; ++i) {
      const float want = depth_difference_mm(g, im, xs[i * 31], ys[i * 31], im.at(xs[i * 31], ys[i * 31]));
      ASSERT_EQ(bits(vec[i]), bits(want)) << "feature " << k << " pixel " << i;
      ASSERT_EQ(bits(ref[i]), bits(want)) << "feature " << k << " pixel " << i;
    }
  }
}

TEST(HandPartForest, OnTheTrainingCameraRescalingIsBitIdenticalToRatiosForcedToOne) {
  const ToyPack train("hf_rescale_same_train.h5", 12, 1), test("hf_rescale_same_test.h5", 4, 2);
  const datasets::DatasetPack train_pack(train.path), test_pack(test.path);
  const RdfSettings s = testing::toy_rdf_settings();
  const HandPartForest forest = train_hand_part_forest(build_pixel_training_set(train_pack, s.pixel_sampling(), s.seed), s);
  ASSERT_TRUE(forest.training_camera.has_value());
  EXPECT_EQ(*forest.training_camera, datasets::icvl_camera());
  // The same trees with the ratios forced to 1 (no training camera: a version-1 model), on either walk.
  HandPartForest forced = forest;
  forced.training_camera.reset();
  HandPartForest forest_pooled = forest, forced_pooled = forced;
  forest_pooled.prepare_inference(false), forced_pooled.prepare_inference(false);
  std::size_t pixels = 0;
  for (std::size_t i = 0; i < test_pack.size(); ++i) {
    const datasets::Frame f = test_pack.load(i);
    ASSERT_EQ(f.camera, datasets::icvl_camera());
    const FrameLabelling want = label_frame(forced, f, {}, i);
    const HandPartForest* walks[] = {&forest, &forest_pooled, &forced_pooled};
    for (const HandPartForest* g : walks) {
      const FrameLabelling got = label_frame(*g, f, {}, i);
      ASSERT_EQ(got.pixel, want.pixel);
      ASSERT_EQ(got.label, want.label);
      ASSERT_EQ(got.posterior.size(), want.posterior.size());
      for (std::size_t k = 0; k < got.posterior.size(); ++k) ASSERT_EQ(bits(got.posterior[k]), bits(want.posterior[k]));
    }
    // And the leaves are those of the offset scale before the ratios existed, 1000 / I(x) alone.
    const ProbeImage im(f.depth, {}, 10000, forest.probe_ratios_for(f.camera));
    for (std::size_t k = 0; k < want.pixel.size(); k += 5) {
      const int x = static_cast<int>(want.pixel[k] % f.depth.width()), y = static_cast<int>(want.pixel[k] / f.depth.width());
      const float scale = 1000.0f / static_cast<float>(im.at(x, y));
      for (std::size_t t = 0; t < forest.trees.size(); ++t) {
        const std::int32_t leaf = forest.trees[t].find_leaf([&](const DepthDifferenceFeature& g) {
          return static_cast<float>(im.at(x + round_offset_px(g.u_dx_px_m * scale), y + round_offset_px(g.u_dy_px_m * scale))) -
                 static_cast<float>(im.at(x + round_offset_px(g.v_dx_px_m * scale), y + round_offset_px(g.v_dy_px_m * scale)));
        });
        ASSERT_EQ(forest.leaf_at(t, im, x, y), forest.leaf_offset[t] + leaf);
      }
      ++pixels;
    }
  }
  EXPECT_GT(pixels, 500u);
}

TEST(PixelTrainingSet, AFrameOnAnotherCameraContributesProbesAtItsRatio) {
  // Odd frames claim a camera of twice the focal length across and four times down. The training
  // camera stays the source's; those frames' probes are the features with offsets x2 and x4 on the
  // training camera (powers of two: the products are exact), in the per-sample responses and in
  // the probe block the trainer evaluates.
  const ToyPack pack_file("hf_rescale_mixed.h5", 4, 3);
  const datasets::DatasetPack pack(pack_file.path);
  const MixedCameraSource mixed(pack, scaled_camera(2, 4));
  const RdfSettings s = testing::toy_rdf_settings();
  const PixelTrainingSet set = build_pixel_training_set(mixed, s.pixel_sampling(), s.seed);
  EXPECT_EQ(set.training_camera, datasets::icvl_camera());
  ASSERT_EQ(set.images.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(set.images[i].ratios(), i % 2 ? (ProbeRatios{2.0f, 4.0f}) : ProbeRatios{}) << "frame " << i;
  const HandPartTrainingContext ctx(set, s.class_count(), s.offset_radius_px_m, {}, 0.5);
  core::RandomStream rng(11);
  std::vector<std::uint32_t> samples;
  for (std::uint32_t k = set.first_sample[1]; k < set.first_sample[2]; ++k) samples.push_back(k);
  ASSERT_FALSE(samples.empty());
  DepthProbeBlock block;
  ctx.load_block(samples.data(), samples.size(), block);
  std::vector<float> responses(samples.size());
  const datasets::Frame f1 = pack.load(1);
  const ProbeImage training_camera_image(f1.depth, segmentation::hand_region(f1, s.pixel_sampling().segmentation), 10000, ProbeRatios{});
  std::size_t differs = 0;
  for (int k = 0; k < 30; ++k) {
    const DepthDifferenceFeature g = draw_depth_difference_feature(rng, s.offset_radius_px_m, 0.5);
    const DepthDifferenceFeature stretched{g.u_dx_px_m * 2, g.u_dy_px_m * 4, g.v_dx_px_m * 2, g.v_dy_px_m * 4};
    ctx.responses(g, block, responses.data());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const std::uint32_t sm = samples[i];
      const float d = training_camera_image.at(set.x_px[sm], set.y_px[sm]);
      const float want = depth_difference_mm(stretched, training_camera_image, set.x_px[sm], set.y_px[sm], d);
      ASSERT_EQ(bits(ctx.response(g, sm)), bits(want)) << "feature " << k << " sample " << sm;
      ASSERT_EQ(bits(responses[i]), bits(want)) << "feature " << k << " sample " << sm;
      differs += want != depth_difference_mm(g, training_camera_image, set.x_px[sm], set.y_px[sm], d);
    }
  }
  EXPECT_GT(differs, 0u);
}

}  // namespace hf::forest
