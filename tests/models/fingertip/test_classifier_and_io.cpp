// The blob SVR, its model file, the settings file and the tracker.
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"

#include "labeling/fingertip_scenes/synthetic_hand.hpp"
#include "models/fingertip/fingertip_tracker.hpp"
#include "models/fingertip/hand_model_estimator.hpp"
#include "train/blob_training_set.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace hf::fingertip {
namespace {

namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) { return fs::temp_directory_path() / ("hf_fingertip_test_" + name); }

BlobClassifier small_classifier(std::uint64_t seed) {
  const HandModelEstimator est{EstimatorSettings{}};
  std::vector<LabelledFeature> samples;
  train::add_synthetic_blobs(datasets::cvar_camera(), 40, 40, seed, est, samples);
  return BlobClassifier::train(samples, SvrParameters{}, 48, 7.5, core::Provenance{"test", "", "", seed, {}});
}

TEST(BlobClassifier, RejectsUnseenNonHandBlobsAndKeepsUnseenHands) {
  const BlobClassifier clf = small_classifier(7);
  const HandModelEstimator est{EstimatorSettings{}};
  std::vector<LabelledFeature> held_out;
  train::add_synthetic_blobs(datasets::cvar_camera(), 15, 40, 12345, est, held_out);  // another seed: unseen scenes
  int hands = 0, hands_kept = 0, others = 0, others_rejected = 0;
  for (const auto& x : held_out) {
    // The SVR's midpoint between its targets 0 and 1: the separation itself, not the estimator's
    // CVAR-chosen default threshold (0.3).
    const bool kept = clf.confidence(x.feature) >= 0.5;
    if (x.is_hand) {
      ++hands;
      hands_kept += kept;
    } else {
      ++others;
      others_rejected += !kept;
    }
  }
  ASSERT_GT(hands, 10);
  ASSERT_GT(others, 5);
  EXPECT_GE(hands_kept, hands * 8 / 10);
  EXPECT_GE(others_rejected, others * 8 / 10);
}

TEST(BlobClassifier, EstimatorWithTheClassifierRejectsAForearmAlone) {
  std::optional<BlobClassifier> clf = small_classifier(7);
  const HandModelEstimator with(EstimatorSettings{}, clf), without{EstimatorSettings{}};
  labeling::DepthScene scene(datasets::cvar_camera());
  scene.add_capsule({10, -30, 480}, {0, 300, 390}, 30);  // forearm ending in a stump
  const datasets::DepthImage depth = scene.render();
  const HandModel a = without.estimate(depth, datasets::cvar_camera());
  const HandModel b = with.estimate(depth, datasets::cvar_camera());
  ASSERT_EQ(a.report.blobs_in_area_window, 1);  // stage 2 alone takes it
  EXPECT_FALSE(b.found);
  ASSERT_EQ(b.report.blob_confidences.size(), 1u);
  EXPECT_LT(b.report.blob_confidences[0], ClassifierSettings{}.confidence_threshold);
}

TEST(BlobClassifier, ModelFileRoundTripGivesTheSameConfidences) {
  const BlobClassifier clf = small_classifier(3);
  const fs::path path = temp_path("svr.h5");
  clf.save(path);
  EXPECT_FALSE(fs::exists(fs::path(path.string() + ".tmp")));
  const BlobClassifier back = BlobClassifier::load(path);
  EXPECT_EQ(back.provenance().seed, 3u);
  EXPECT_EQ(back.hand_samples(), clf.hand_samples());
  core::FrameRandomStream rng(5, 0);
  const HandModelEstimator est{EstimatorSettings{}};
  for (const auto& b : est.blob_features(labeling::make_synthetic_hand(datasets::cvar_camera(), labeling::random_hand_pose(rng)).scene.render(), datasets::cvar_camera()))
    EXPECT_DOUBLE_EQ(back.confidence(b.feature), clf.confidence(b.feature));
  fs::remove(path);
}

TEST(BlobClassifier, SameSeedGivesTheSameModelBytes) {
  const fs::path a = temp_path("a.h5"), b = temp_path("b.h5");
  small_classifier(9).save(a);
  small_classifier(9).save(b);
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(fa)), {}), sb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_FALSE(sa.empty());
  EXPECT_EQ(sa, sb);
  fs::remove(a);
  fs::remove(b);
}

TEST(BlobClassifier, ErrorsNameTheProblem) {
  EXPECT_THROW(BlobClassifier::train({}, SvrParameters{}, 48, 7.5, {}), core::Error);
  std::vector<LabelledFeature> one_class{{std::vector<float>(48, 1.0f), true}, {std::vector<float>(48, 2.0f), true}};
  try {
    BlobClassifier::train(one_class, SvrParameters{}, 48, 7.5, {});
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("both classes"), std::string::npos);
  }
  const fs::path junk = temp_path("junk.h5");
  std::ofstream(junk) << "not hdf5";
  try {
    BlobClassifier::load(junk);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find(junk.string()), std::string::npos);
  }
  fs::remove(junk);
}

TEST(BlobClassifier, ModelFileWithImpossibleRayGeometryIsRefused) {
  const fs::path path = temp_path("svr_rays.h5"), bad = temp_path("svr_rays_bad.h5");
  small_classifier(4).save(path);
  const auto error_with = [&](const char* name, double value) {
    fs::copy_file(path, bad, fs::copy_options::overwrite_existing);
    {
      H5::H5File f(bad.string(), H5F_ACC_RDWR);
      H5::Group root = f.openGroup("/");
      root.removeAttr(name);
      core::h5::write_attribute(root, name, value);
    }
    try {
      BlobClassifier::load(bad);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_with("ray_step_deg", std::nan("")), bad.string() + ": attribute ray_step_deg is nan, outside (0, 360]");
  EXPECT_EQ(error_with("ray_step_deg", -7.5), bad.string() + ": attribute ray_step_deg is -7.5, outside (0, 360]");
  fs::remove(path);
  fs::remove(bad);
}

TEST(Settings, EveryNumberHasTheRangeItsUnitStates) {
  const fs::path path = temp_path("range.toml");
  const auto error = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      EstimatorSettings::from_toml_file(path);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string at = path.string() + ":2: setting ";
  EXPECT_EQ(error("[fingertips]\nfinger_radius_mm = -4.0\n"), at + "'fingertips.finger_radius_mm' must be in [0, 10000], not -4");
  EXPECT_EQ(error("[classifier]\nconfidence_threshold = 1.5\n"), at + "'classifier.confidence_threshold' must be in [0, 1], not 1.5");
  EXPECT_EQ(error("[blobs]\nmax_depth_mm = nan\n"), at + "'blobs.max_depth_mm' must be in [0, 10000], not nan");
  EXPECT_EQ(error("[tracker]\nmax_missed_frames = -1\n"), at + "'tracker.max_missed_frames' must be in [0, 1000000], not -1");
  // A model file's JSON goes through the same ranges.
  nlohmann::json j = EstimatorSettings{}.to_json();
  j["planes"]["max_depth_jump_mm"] = -1.0;
  try {
    EstimatorSettings::from_json(j, "m.h5");
    FAIL() << "a negative depth jump was accepted";
  } catch (const core::Error& e) {
    EXPECT_STREQ(e.what(), "m.h5: setting 'planes.max_depth_jump_mm' must be in [0, 10000], not -1");
  }
  fs::remove(path);
}

TEST(Settings, TomlOverridesAndJsonRoundTrip) {
  const fs::path path = temp_path("settings.toml");
  std::ofstream(path) << "[blobs]\nmax_area_m2 = 0.05\n[fingertips]\nmax_fingertips = 3\n";
  const EstimatorSettings s = EstimatorSettings::from_toml_file(path);
  EXPECT_DOUBLE_EQ(s.blobs.max_area_m2, 0.05);
  EXPECT_EQ(s.fingertips.max_fingertips, 3);
  EXPECT_DOUBLE_EQ(s.planes.min_plane_area_m2, EstimatorSettings{}.planes.min_plane_area_m2);
  const EstimatorSettings back = EstimatorSettings::from_json(s.to_json(), "round trip");
  EXPECT_EQ(back.to_json(), s.to_json());
  fs::remove(path);
}

TEST(Settings, UnknownKeysAndBadValuesAreErrorsNamingFileAndKey) {
  const fs::path path = temp_path("bad.toml");
  std::ofstream(path) << "[fingertips]\nmax_fingertip = 3\n";
  try {
    EstimatorSettings::from_toml_file(path);
    FAIL();
  } catch (const core::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path.string()), std::string::npos);
    EXPECT_NE(m.find("fingertips.max_fingertip"), std::string::npos);
  }
  std::ofstream(path) << "[planes]\nnormal_method = \"ransac\"\n";
  EXPECT_THROW(EstimatorSettings::from_toml_file(path), core::Error);
  std::ofstream(path) << "[blobs]\nmax_area_m2 = \"big\"\n";
  EXPECT_THROW(EstimatorSettings::from_toml_file(path), core::Error);
  std::ofstream(path) << "[blobs\n";
  EXPECT_THROW(EstimatorSettings::from_toml_file(path), core::Error);
  fs::remove(path);
}

// Known limitation: with PCL's smoothed normals the hand resting on the wall is removed with it
// in this scene (see models/fingertip/README.md), so only the wall is asserted here.
TEST(Settings, PclIntegralNormalsAlsoFindTheWall) {
  EstimatorSettings s;
  s.planes.normal_method = "pcl_integral";
  core::FrameRandomStream rng(4, 0);
  const datasets::DepthImage d = labeling::make_benchmark_scene(datasets::cvar_camera(), "hand+clutter+plane", rng);
  const HandModel m = HandModelEstimator(s).estimate(d, datasets::cvar_camera());
  EXPECT_GE(m.report.planes_removed, 1);
  EXPECT_GT(m.report.plane_pixels_removed, 20000u);
}

TEST(Tracker, HoldsAnOccludedTipThenDropsIt) {
  TrackerSettings ts;
  ts.max_missed_frames = 2;
  FingertipTracker tracker(ts);
  auto frame = [](std::vector<Eigen::Vector3d> tips) {
    HandModel m;
    m.found = true;
    for (const auto& t : tips) {
      m.fingertips[m.detected_fingertips].xyz_mm = t;
      m.fingertips[m.detected_fingertips++].valid = true;
    }
    return m;
  };
  HandModel a = frame({{0, 0, 500}, {30, 0, 500}});
  tracker.update(a);
  HandModel b = frame({{2, 1, 500}});  // the second tip is occluded
  tracker.update(b);
  ASSERT_TRUE(b.fingertips[1].valid);
  EXPECT_TRUE(b.fingertips[1].held);
  EXPECT_NEAR((b.fingertips[1].xyz_mm - Eigen::Vector3d(30, 0, 500)).norm(), 0.0, 1e-9);
  EXPECT_EQ(b.detected_fingertips_mm().size(), 1u);  // held tips are not detections
  HandModel c = frame({{3, 1, 500}});
  tracker.update(c);
  EXPECT_TRUE(c.fingertips[1].held);
  HandModel d = frame({{3, 1, 500}});
  tracker.update(d);
  EXPECT_FALSE(d.fingertips[1].valid);  // missed three frames: dropped
}

}  // namespace
}  // namespace hf::fingertip
