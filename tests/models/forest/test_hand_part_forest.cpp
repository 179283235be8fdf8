#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"
#include "eval/pixel_scoring.hpp"
#include "models/forest/hand_parts/depth_probe_block.hpp"
#include "models/forest/hand_parts/frame_labelling.hpp"
#include "models/forest/hand_parts/hand_part_forest_trainer.hpp"
#include "toy_hand_pack.hpp"

#include <bit>
#include <cmath>
#include <gtest/gtest.h>
#include <omp.h>

namespace hf::forest {

namespace fs = std::filesystem;

namespace {

struct ToyPacks {
  fs::path train = fs::temp_directory_path() / "hf_forest_toy_train.h5";
  fs::path test = fs::temp_directory_path() / "hf_forest_toy_test.h5";
  ToyPacks() {
    testing::write_toy_hand_pack(train, 12, 1);
    testing::write_toy_hand_pack(test, 4, 2);
  }
  ~ToyPacks() {
    fs::remove(train);
    fs::remove(test);
  }
};
}  // namespace

TEST(PixelTrainingSet, ReservoirSamplesLabelledHandPixels) {
  const ToyPacks packs;
  const datasets::DatasetPack pack(packs.train);
  const RdfSettings s = testing::toy_rdf_settings();
  const PixelTrainingSet a = build_pixel_training_set(pack, s.pixel_sampling(), s.seed);
  ASSERT_EQ(a.images.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(a.first_sample[i + 1] - a.first_sample[i], 300u);
  const datasets::Frame f = pack.load(3);
  for (std::uint32_t k = a.first_sample[3]; k < a.first_sample[4]; ++k) {
    EXPECT_EQ(a.label[k], f.parts->at(a.x_px[k], a.y_px[k]));
    EXPECT_TRUE(f.depth.valid(a.x_px[k], a.y_px[k]));
  }
  const auto counts = a.class_counts(17);
  EXPECT_GT(counts[0], 0u);
  EXPECT_GT(counts[4], 0u);
  EXPECT_GT(counts[16], 0u);
  EXPECT_EQ(counts[0] + counts[4] + counts[16], a.sample_count());
  // Same seed, same pixels; another seed, other pixels.
  const PixelTrainingSet b = build_pixel_training_set(pack, s.pixel_sampling(), s.seed);
  EXPECT_EQ(a.x_px, b.x_px);
  EXPECT_EQ(a.content_fingerprint, b.content_fingerprint);
  const PixelTrainingSet c = build_pixel_training_set(pack, s.pixel_sampling(), s.seed + 1);
  EXPECT_NE(a.x_px, c.x_px);
}

TEST(DepthDifferenceFeature, UnaryFractionZeroesTheSecondOffset) {
  core::RandomStream a(7), b(7), c(7);
  int unary = 0;
  for (int i = 0; i < 200; ++i) {
    const DepthDifferenceFeature plain = draw_depth_difference_feature(a, 30.0);
    EXPECT_TRUE(plain == draw_depth_difference_feature(b, 30.0, 0.0));  // no extra draw at 0
    EXPECT_LE(std::hypot(plain.v_dx_px_m, plain.v_dy_px_m), 30.0f);
    EXPECT_NE(plain.v_dx_px_m, 0.0f);
    const DepthDifferenceFeature half = draw_depth_difference_feature(c, 30.0, 0.5);
    unary += half.v_dx_px_m == 0.0f && half.v_dy_px_m == 0.0f;
  }
  EXPECT_GT(unary, 70);
  EXPECT_LT(unary, 130);
  // F = I(x + u / I(x)) - I(x) on a step: the probe on the far side reads the step height.
  datasets::DepthImage d(8, 1);
  for (int x = 0; x < 8; ++x) d.set(x, 0, x < 4 ? 500.0f : 540.0f);
  const ProbeImage im(d, {}, 10000, ProbeRatios{});
  DepthDifferenceFeature f;
  f.u_dx_px_m = 1.0f;  // 2 px at 0.5 m
  EXPECT_FLOAT_EQ(depth_difference_mm(f, im, 2, 0, 500.0f), 40.0f);
  EXPECT_FLOAT_EQ(depth_difference_mm(f, im, 0, 0, 500.0f), 0.0f);
}

TEST(DepthProbeBlock, VectorProbesEqualTheScalarFeatureBitForBit) {
  // A real training set (toy frames: crops of several sizes, probes inside, on the crop border and
  // far off it), blocks of 37 pixels (two full 16-lane steps and a scalar tail), features of every
  // radius including unary ones and offsets that land exactly on pixel boundaries.
  const ToyPacks packs;
  const datasets::DatasetPack train(packs.train);
  RdfSettings s = testing::toy_rdf_settings();
  s.pixels_per_image = 40;
  const PixelTrainingSet set = build_pixel_training_set(train, s.pixel_sampling(), s.seed);
  ASSERT_GT(set.sample_count(), 200u);
  core::RandomStream rng(3);
  std::vector<DepthDifferenceFeature> features;
  for (int i = 0; i < 60; ++i) features.push_back(draw_depth_difference_feature(rng, i < 30 ? 8.0 : 200.0, 0.5));
  features.push_back({0.5f, -0.5f, 0.0f, 0.0f});
  features.push_back({0.0f, 0.0f, 0.0f, 0.0f});
  std::size_t compared = 0, off_crop = 0;
  for (std::size_t b0 = 0; b0 + 37 <= set.sample_count(); b0 += 37) {
    DepthProbeBlock block;
    for (std::size_t k = b0; k < b0 + 37; ++k) block.push(set.images[set.image_of[k]], set.x_px[k], set.y_px[k]);
    std::vector<float> vec(37), ref(37);
    for (const auto& f : features) {
      depth_differences(f, block, vec.data());
      depth_differences_portable(f, block, ref.data());
      for (std::size_t i = 0; i < 37; ++i) {
        const std::size_t k = b0 + i;
        const ProbeImage& im = set.images[set.image_of[k]];
        const float want = depth_difference_mm(f, im, set.x_px[k], set.y_px[k], im.at(set.x_px[k], set.y_px[k]));
        ASSERT_EQ(std::bit_cast<std::uint32_t>(vec[i]), std::bit_cast<std::uint32_t>(want)) << "sample " << k;
        ASSERT_EQ(std::bit_cast<std::uint32_t>(ref[i]), std::bit_cast<std::uint32_t>(want)) << "sample " << k;
        off_crop += want <= -5000.0f || want >= 5000.0f;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 10000u);
  EXPECT_GT(off_crop, 100u);  // the far probes did leave the crops
}

TEST(HandPartForest, SubsampledSplitScoringLearnsTheToyPartsOnAnyThreadCount) {
  const ToyPacks packs;
  const datasets::DatasetPack train(packs.train);
  RdfSettings s = testing::toy_rdf_settings();
  s.max_scoring_samples = 500;  // the root has 3,600 samples: the top levels score on subsets
  const PixelTrainingSet set = build_pixel_training_set(train, s.pixel_sampling(), s.seed);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  RdfTrainingReport report;
  const HandPartForest one = train_hand_part_forest(set, s, &report);
  omp_set_num_threads(2);
  const HandPartForest two = train_hand_part_forest(set, s);
  omp_set_num_threads(saved);
  EXPECT_TRUE(one == two);
  s.max_scoring_samples = 0;
  EXPECT_FALSE(train_hand_part_forest(set, s) == one);  // the subsets did change the splits
  // The forest still labels its training pixels.
  EXPECT_GE(eval::score_pixel_samples(one, set).mean_class_accuracy(), 0.97);
}

TEST(HandPartForest, LearnsToyPartsFromDepthDifferences) {
  const ToyPacks packs;
  const datasets::DatasetPack train(packs.train), test(packs.test);
  const RdfSettings s = testing::toy_rdf_settings();
  const PixelTrainingSet set = build_pixel_training_set(train, s.pixel_sampling(), s.seed);
  RdfTrainingReport report;
  const HandPartForest forest = train_hand_part_forest(set, s, &report);
  ASSERT_EQ(forest.trees.size(), 2u);
  EXPECT_EQ(report.samples, set.sample_count());
  EXPECT_GT(report.peak_working_bytes, 0u);
  EXPECT_EQ(report.model_bytes, forest.memory_bytes());
  // Leaf posteriors are distributions.
  const std::vector<float> dense = forest.dense_leaf_posterior();
  ASSERT_EQ(dense.size(), forest.leaf_count() * forest.class_count());
  for (std::size_t l = 0; l < forest.leaf_count(); ++l) {
    double sum = 0;
    for (int c = 0; c < forest.class_count(); ++c) sum += dense[l * forest.class_count() + c];
    EXPECT_NEAR(sum, 1.0, 1e-5);
  }
  // Training pixels (each tree saw a bootstrap bag of the frames, so not all of them).
  EXPECT_GE(eval::score_pixel_samples(forest, set).mean_class_accuracy(), 0.98);
  // leaf_at (offset scale once per pixel) reaches the leaves of find_leaf (Eq. 1 node by node).
  for (std::size_t k = 0; k < set.sample_count(); k += 7)
    for (std::size_t t = 0; t < forest.trees.size(); ++t) {
      const ProbeImage& im = set.images[set.image_of[k]];
      const float d = im.at(set.x_px[k], set.y_px[k]);
      const std::int32_t soa = forest.trees[t].find_leaf(
          [&](const DepthDifferenceFeature& f) { return depth_difference_mm(f, im, set.x_px[k], set.y_px[k], d); });
      ASSERT_EQ(forest.leaf_at(t, im, set.x_px[k], set.y_px[k]), forest.leaf_offset[t] + soa);
    }
  // The lockstep batch gives the same posteriors as one pixel at a time (image 1: a run of 13
  // pixels, so the last group of 8 lanes is partly filled).
  {
    const std::size_t k0 = set.first_sample[1], n = std::min<std::size_t>(13, set.first_sample[2] - k0);
    ASSERT_GT(n, 8u);
    std::vector<float> batch(n * forest.class_count()), one(forest.class_count());
    forest.posteriors(set.images[1], set.x_px.data() + k0, set.y_px.data() + k0, n, batch.data());
    for (std::size_t i = 0; i < n; ++i) {
      forest.posterior(set.images[1], set.x_px[k0 + i], set.y_px[k0 + i], one.data());
      for (int c = 0; c < forest.class_count(); ++c) ASSERT_EQ(batch[i * forest.class_count() + c], one[c]);
    }
  }
  // Held-out frames of another seed: every hand pixel labelled, nearly all right.
  eval::ConfusionMatrix m(forest.class_count());
  for (std::size_t i = 0; i < test.size(); ++i) {
    const datasets::Frame f = test.load(i);
    const FrameLabelling l = label_frame(forest, f, {}, i);
    EXPECT_EQ(l.pixel.size(), f.depth.valid_count());
    for (std::size_t k = 0; k < l.pixel.size(); ++k) m.add(f.parts->labels[l.pixel[k]], l.label[k]);
  }
  EXPECT_GT(m.total(), 3000u);
  EXPECT_GE(m.mean_class_accuracy(), 0.94) << m.to_json().dump();
  // A subset of 100 pixels per frame.
  LabellingSettings subset;
  subset.max_pixels = 100;
  const FrameLabelling l = label_frame(forest, test.load(0), subset, 0);
  EXPECT_EQ(l.pixel.size(), 100u);
  EXPECT_TRUE(std::is_sorted(l.pixel.begin(), l.pixel.end()));
}

// With the posterior filter on, the labels come from the filtered posteriors but `posterior` (what
// the mean shift weighs by) and `forest_label` stay Eq. (4) and its argmax, as with the filter off.
TEST(HandPartForest, ThePosteriorFilterDecidesTheLabelsButLeavesEq4ToTheMeanShift) {
  const ToyPacks packs;
  const datasets::DatasetPack train(packs.train), test(packs.test);
  RdfSettings s = testing::toy_rdf_settings();
  s.max_depth = 6;  // a weak forest, so that the filter has labels to change
  const HandPartForest forest = train_hand_part_forest(build_pixel_training_set(train, s.pixel_sampling(), 3), s);
  LabellingSettings filtered;
  filtered.filter = {8.0, 15.0};
  std::size_t changed = 0;
  for (std::size_t i = 0; i < test.size(); ++i) {
    const datasets::Frame f = test.load(i);
    const FrameLabelling plain = label_frame(forest, f, {}, i), l = label_frame(forest, f, filtered, i);
    ASSERT_EQ(l.pixel, plain.pixel);
    EXPECT_EQ(l.posterior, plain.posterior);
    EXPECT_EQ(l.forest_label, plain.label);
    EXPECT_EQ(plain.forest_label, plain.label);
    for (std::size_t k = 0; k < l.pixel.size(); ++k) changed += l.label[k] != plain.label[k];
  }
  EXPECT_GT(changed, 0u);
}

TEST(HandPartForest, SameSeedSameForestOnAnyThreadCount) {
  const ToyPacks packs;
  const datasets::DatasetPack train(packs.train);
  RdfSettings s = testing::toy_rdf_settings();
  s.max_depth = 14;
  s.balance_classes = false;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const HandPartForest one = train_hand_part_forest(build_pixel_training_set(train, s.pixel_sampling(), s.seed), s);
  omp_set_num_threads(3);
  const HandPartForest three = train_hand_part_forest(build_pixel_training_set(train, s.pixel_sampling(), s.seed), s);
  omp_set_num_threads(saved);
  EXPECT_TRUE(one == three);
  EXPECT_GT(one.trees[0].split_count(), 3u);
}

TEST(HandPartForest, FramesWithoutLabelsAreRejected) {
  const fs::path path = fs::temp_directory_path() / "hf_forest_nolabels.h5";
  {
    const datasets::Camera cam = datasets::icvl_camera();
    datasets::DatasetPackWriter w(path, datasets::PackHeader{cam, "icvl", {}, false, core::Provenance{"t"}});
    datasets::Frame f;
    f.id = "x/0";
    f.camera = cam;
    f.depth = datasets::DepthImage(cam.width_px, cam.height_px);
    f.layout = &datasets::benchmark_joints("icvl").layout;
    f.joints = datasets::JointPositions(16);
    w.append(f);
    w.commit();
  }
  const datasets::DatasetPack pack(path);
  try {
    build_pixel_training_set(pack, testing::toy_rdf_settings().pixel_sampling(), 1);
    ADD_FAILURE() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no part labels"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(HandPartForest, BatchedPosteriorsEqualPixelByPixelForEveryBatchSize) {
  const ToyPacks packs;
  const datasets::DatasetPack train(packs.train);
  RdfSettings s = testing::toy_rdf_settings();
  s.trees = 3;
  s.max_depth = 16;
  const PixelTrainingSet set = build_pixel_training_set(train, s.pixel_sampling(), s.seed);
  const HandPartForest forest = train_hand_part_forest(set, s);
  // The same forest assembled from dense leaf rows, as a trainer or a loader does: it refuses to
  // label until prepared, then equals the trained one.
  HandPartForest assembled;
  assembled.settings = forest.settings;
  assembled.trees = forest.trees;
  assembled.leaf_offset = forest.leaf_offset;
  assembled.leaf_posterior = forest.dense_leaf_posterior();
  EXPECT_EQ(assembled.leaf_count(), forest.leaf_count());
  std::vector<float> scratch(forest.class_count());
  EXPECT_THROW(assembled.posterior(set.images[2], set.x_px[0], set.y_px[0], scratch.data()), core::Error);
  assembled.prepare_inference();
  EXPECT_TRUE(assembled == forest);
  EXPECT_TRUE(assembled.leaf_posterior.empty());
  EXPECT_EQ(assembled.memory_bytes(), forest.memory_bytes());
  // The scalar pool of walks (what CPUs without AVX-512 run; on this one the prepared forest walks
  // in lockstep when it can).
  HandPartForest pooled = forest;
  pooled.prepare_inference(false);
  EXPECT_FALSE(pooled.uses_lockstep_walk());
  EXPECT_EQ(forest.uses_lockstep_walk(), lockstep_walk_available());
  const std::size_t C = static_cast<std::size_t>(forest.class_count());
  const std::vector<float> dense = forest.dense_leaf_posterior();
  const std::size_t k0 = set.first_sample[2], run = set.first_sample[3] - k0;
  ASSERT_EQ(run, 300u);
  std::vector<float> one(C);
  // Pool sizes below, at and above the 16 walks in flight, and a whole frame's run of pixels.
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{9}, std::size_t{15}, std::size_t{16},
                              std::size_t{17}, std::size_t{61}, run}) {
    const HandPartForest* forests[] = {&forest, &pooled};
    for (const HandPartForest* f : forests) {
      std::vector<float> batch(n * C + 1, -1.0f);  // one guard value past the end
      f->posteriors(set.images[2], set.x_px.data() + k0, set.y_px.data() + k0, n, batch.data());
      for (std::size_t i = 0; i < n; ++i) {
        forest.posterior(set.images[2], set.x_px[k0 + i], set.y_px[k0 + i], one.data());
        // Eq. (4) on the dense rows as the forest held them before the sparse table: 0 + P_1 +
        // P_2 + P_3, then * 1/T; the sparse sums must have the same bits.
        std::vector<float> want(C, 0.0f);
        for (std::size_t t = 0; t < forest.trees.size(); ++t) {
          const std::size_t leaf = static_cast<std::size_t>(forest.leaf_at(t, set.images[2], set.x_px[k0 + i], set.y_px[k0 + i]));
          for (std::size_t c = 0; c < C; ++c) want[c] += dense[leaf * C + c];
        }
        for (std::size_t c = 0; c < C; ++c) want[c] *= 1.0f / static_cast<float>(forest.trees.size());
        for (std::size_t c = 0; c < C; ++c) {
          ASSERT_EQ(std::bit_cast<std::uint32_t>(one[c]), std::bit_cast<std::uint32_t>(want[c])) << "pixel " << i;
          ASSERT_EQ(std::bit_cast<std::uint32_t>(batch[i * C + c]), std::bit_cast<std::uint32_t>(one[c]))
              << "n " << n << " pixel " << i;
        }
        // Eq. (4) averages distributions, so each posterior is one too.
        float sum = 0;
        for (std::size_t c = 0; c < C; ++c) sum += one[c];
        EXPECT_NEAR(sum, 1.0f, 1e-5f);
      }
      EXPECT_EQ(batch[n * C], -1.0f) << "wrote past pixel " << n;
    }
  }
  // The per-pixel leaf, with the offset scale computed once per pixel, is the leaf that Eq. (1)
  // evaluated node by node (depth_difference_mm) reaches in the stored tables.
  for (std::size_t k = k0; k < k0 + run; ++k)
    for (std::size_t t = 0; t < forest.trees.size(); ++t) {
      const ProbeImage& im = set.images[2];
      const float d = im.at(set.x_px[k], set.y_px[k]);
      const std::int32_t soa = forest.trees[t].find_leaf(
          [&](const DepthDifferenceFeature& f) { return depth_difference_mm(f, im, set.x_px[k], set.y_px[k], d); });
      ASSERT_EQ(forest.leaf_at(t, im, set.x_px[k], set.y_px[k]), forest.leaf_offset[t] + soa);
    }
}

TEST(HandPartForest, HandBuiltTreesGiveTheirRowsWithEitherWalk) {
  // Tree 0 is a single leaf (root < 0); tree 1 splits on the unary test I(x + 2 px) - I(x) < 20 mm:
  // on a 40 mm step the pixels left of it go right (the probe reads the step), the others left.
  datasets::DepthImage d(24, 1);
  for (int x = 0; x < 24; ++x) d.set(x, 0, x < 12 ? 500.0f : 540.0f);
  const ProbeImage im(d, {}, 10000, ProbeRatios{});
  HandPartForest f;
  const int C = f.class_count();
  TreeTable<DepthDifferenceFeature> single, split;
  single.leaf_count = 1;
  split.root = split.add_split({1.0f, 0.0f, 0.0f, 0.0f}, 20.0f);  // 1 px·m = 2 px at 0.5 m
  split.set_child(split.root, true, leaf_ref(0));
  split.set_child(split.root, false, leaf_ref(1));
  split.leaf_count = 2;
  f.trees = {single, split};
  f.leaf_offset = {0, 1};
  f.leaf_posterior.assign(3 * C, 0.0f);
  f.leaf_posterior[0 * C + 2] = 1.0f;                                    // tree 0: part 2
  f.leaf_posterior[1 * C + 2] = 0.5f, f.leaf_posterior[1 * C + 5] = 0.5f;  // tree 1, left
  f.leaf_posterior[2 * C + 7] = 1.0f;                                    // tree 1, right
  f.prepare_inference();
  EXPECT_EQ(f.leaves.entry_count(), 1u + 2u + 1u);
  std::vector<std::uint16_t> xs, ys;
  for (int x = 0; x < 22; ++x) xs.push_back(static_cast<std::uint16_t>(x)), ys.push_back(0);
  HandPartForest pooled = f;
  pooled.prepare_inference(false);
  for (const HandPartForest* g : {&f, &pooled}) {
    std::vector<float> batch(xs.size() * C);
    g->posteriors(im, xs.data(), ys.data(), xs.size(), batch.data());
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const bool at_step = xs[i] >= 10 && xs[i] < 12;  // the probe 2 px right lands on the step
      const float* p = batch.data() + i * C;
      EXPECT_EQ(g->leaf_at(1, im, xs[i], 0), at_step ? 2 : 1) << "x " << xs[i];
      EXPECT_EQ(p[2], at_step ? 0.5f : 0.75f) << "x " << xs[i];
      EXPECT_EQ(p[5], at_step ? 0.0f : 0.25f);
      EXPECT_EQ(p[7], at_step ? 0.5f : 0.0f);
      EXPECT_EQ(HandPartForest::argmax(p, C), 2);
    }
  }
}

TEST(LeafPosteriorTable, SparseRowsHoldTheDenseFloatsAndShareIdenticalRows) {
  // Four classes: a pure leaf twice, a mixed row twice, a row of the smallest positive float, a
  // row with a negative zero (a zero: left out, read back as +0).
  const std::vector<float> dense = {0, 1, 0, 0,       0.25f, 0, 0.75f, 0,  0, 1, 0, 0,
                                    0.25f, 0, 0.75f, 0, 1e-45f, 0, 0, 1.0f - 1e-7f, -0.0f, 0, 0.5f, 0.5f};
  const LeafPosteriorTable t(dense, 4);
  ASSERT_EQ(t.leaf_count(), 6u);
  EXPECT_EQ(t.entry_count(), 1u + 2u + 2u + 2u);  // the repeated rows share their entries
  const std::vector<float> back = t.dense();
  ASSERT_EQ(back.size(), dense.size());
  for (std::size_t i = 0; i < dense.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint32_t>(back[i]), std::bit_cast<std::uint32_t>(dense[i] == 0.0f ? 0.0f : dense[i]))
        << "value " << i;
  // add_to: the dense row added to a running sum, bit for bit.
  float sum[4] = {0.1f, 0.2f, 0.3f, 0.4f}, want[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  t.add_to(1, sum);
  for (int c = 0; c < 4; ++c) want[c] += dense[4 + c];
  for (int c = 0; c < 4; ++c) EXPECT_EQ(std::bit_cast<std::uint32_t>(sum[c]), std::bit_cast<std::uint32_t>(want[c]));
  EXPECT_LT(t.memory_bytes(), dense.size() * sizeof(float));
  EXPECT_TRUE(t == LeafPosteriorTable(back, 4));
  EXPECT_THROW(LeafPosteriorTable(dense, 5), core::Error);  // 24 values are not rows of 5
  EXPECT_THROW(LeafPosteriorTable(dense, 0), core::Error);
  EXPECT_THROW(LeafPosteriorTable(std::vector<float>(33), 33), core::Error);
}

}  // namespace hf::forest
