// The RER model file: a round trip of version 1 keeps every value, version 2 keeps the folded tiers
// to the bit (the same predictions as version 1, in a file a fraction of its size), and the reader refuses a wrong kind, sizes that disagree, non-finite values, a tier count that differs from
// the settings, and offsets beyond the radius, each with one line naming the file.
#include "models/rer/rer_model_file.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/model_file.hpp"
#include "models/rer/file_fingerprint.hpp"
#include "rer_test_frames.hpp"

#include <fstream>
#include <gtest/gtest.h>

namespace hf::rer {
namespace {

namespace fs = std::filesystem;

std::string load_error(const fs::path& p) {
  try {
    load_rer_model(p);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

// Saves `m`, then lets `edit` change the file in place.
template <typename Edit>
fs::path edited(const std::string& name, const RerModel& m, Edit&& edit, RerStorage storage = RerStorage::kPcaAndRidge) {
  const fs::path p = fs::temp_directory_path() / ("rer_file_" + name + ".h5");
  save_rer_model(p, m, storage);
  H5::H5File f(p.string(), H5F_ACC_RDWR);
  H5::Group root = f.openGroup("/");
  edit(root);
  return p;
}

TEST(RerModelFile, RoundTripKeepsEveryValue) {
  const RerModel m = testing::random_model(2, 3, 4);
  const fs::path p = fs::temp_directory_path() / "rer_file_round_trip.h5";
  save_rer_model(p, m, RerStorage::kPcaAndRidge);
  const RerModel l = load_rer_model(p);
  EXPECT_EQ(l.settings.to_json(), m.settings.to_json());
  EXPECT_EQ(l.depth_range_mm, m.depth_range_mm);
  EXPECT_EQ(l.offsets_mm, m.offsets_mm);
  ASSERT_EQ(l.tiers.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(l.tiers[k].pca.mean, m.tiers[k].pca.mean);
    EXPECT_EQ(l.tiers[k].pca.basis, m.tiers[k].pca.basis);  // float-exact: the model keeps the stored precision
    EXPECT_EQ(l.tiers[k].pca.variance, m.tiers[k].pca.variance);
    EXPECT_EQ(l.tiers[k].ridge.r, m.tiers[k].ridge.r);
    EXPECT_EQ(l.tiers[k].ridge.b, m.tiers[k].ridge.b);
    EXPECT_EQ(l.tiers[k].w, m.tiers[k].w);
    EXPECT_EQ(l.tiers[k].c, m.tiers[k].c);
  }
  EXPECT_EQ(l.tracker.tracker_fnv1a, m.tracker.tracker_fnv1a);
  EXPECT_EQ(l.tracker.forest_fnv1a, m.tracker.forest_fnv1a);
  EXPECT_EQ(l.tracker.tracker_model, m.tracker.tracker_model);
  EXPECT_EQ(l.training_camera, m.training_camera);
  EXPECT_EQ(l.training_report, m.training_report);
  // Saving what was loaded gives the same bytes.
  const fs::path q = fs::temp_directory_path() / "rer_file_round_trip2.h5";
  save_rer_model(q, l, RerStorage::kPcaAndRidge);
  EXPECT_EQ(file_fingerprint_fnv1a(p), file_fingerprint_fnv1a(q));
}

TEST(RerModelFile, FoldedVersionPredictsTheSameInAFractionOfTheSize) {
  // f = 40 features per joint (D = 840), 400 components: the PCA basis (D × c) dominates version 1
  // as it does a trained model's (c ≈ 1,000 at f = 500), and W is 63 × D.
  const RerModel m = testing::random_model(2, 40, 400);
  const fs::path v1 = fs::temp_directory_path() / "rer_file_v1.h5", v2 = fs::temp_directory_path() / "rer_file_v2.h5";
  save_rer_model(v1, m, RerStorage::kPcaAndRidge);
  save_rer_model(v2, m);  // the default: folded
  const auto version = [](const fs::path& p) {
    const H5::H5File f = core::h5::open_read(p);
    return models::read_model_header(f.openGroup("/"), p, kRerKind, {kRerPcaFormatVersion, kRerFormatVersion}).format_version;
  };
  EXPECT_EQ(version(v1), kRerPcaFormatVersion);
  EXPECT_EQ(version(v2), kRerFormatVersion);
  const RerModel a = load_rer_model(v1), b = load_rer_model(v2);
  ASSERT_EQ(b.tiers.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(b.tiers[k].w, a.tiers[k].w);  // bit for bit: version 2 stores the matrix version 1 folds to
    EXPECT_EQ(b.tiers[k].c, a.tiers[k].c);
    EXPECT_EQ(b.tiers[k].w, m.tiers[k].w);
    EXPECT_EQ(b.tiers[k].pca.variance, m.tiers[k].pca.variance);
    EXPECT_EQ(b.tiers[k].pca.total_variance, m.tiers[k].pca.total_variance);
    EXPECT_EQ(b.tiers[k].pca.basis.size(), 0);
  }
  // The same refined joints on a frame.
  const datasets::Frame f = testing::sphere_frames(1)[0];
  datasets::JointPositions start = f.joints;
  start.xyz_mm.array() += 4.0;
  const datasets::JointPositions ra = refine_joints(a, f, start), rb = refine_joints(b, f, start);
  EXPECT_EQ(ra.xyz_mm, rb.xyz_mm);
  EXPECT_NE(ra.xyz_mm, start.xyz_mm);
  // 63 × D floats per tier against D × c floats and D + 63 × (c + 1) doubles: about 63 / c of it.
  EXPECT_LT(fs::file_size(v2) * 5, fs::file_size(v1));
  // A folded model saves folded again to the same bytes, and cannot be saved as version 1.
  const fs::path again = fs::temp_directory_path() / "rer_file_v2_again.h5";
  save_rer_model(again, b);
  EXPECT_EQ(file_fingerprint_fnv1a(again), file_fingerprint_fnv1a(v2));
  EXPECT_THROW(save_rer_model(fs::temp_directory_path() / "rer_file_v1_from_v2.h5", b, RerStorage::kPcaAndRidge), core::Error);
}

TEST(RerModelFile, FoldedReaderRefusals) {
  const RerModel m = testing::random_model(2, 3, 4);
  const fs::path short_w = edited(
      "short_w", m,
      [&](H5::Group& root) {
        H5::Group t = root.openGroup("tiers/0");
        t.unlink("w");
        const std::vector<float> w(63 * 62, 0.0f);
        core::h5::write_dataset(t, "w", {63, 62}, w.data());
      },
      RerStorage::kFolded);
  EXPECT_EQ(load_error(short_w), short_w.string() + " /tiers/0: dataset 'w' is 63 x 62, not 63 x 63");
  const fs::path nan_c = edited(
      "nan_c", m,
      [&](H5::Group& root) {
        H5::Group t = root.openGroup("tiers/1");
        t.unlink("c");
        std::vector<float> c(63, 0.0f);
        c[7] = std::numeric_limits<float>::infinity();
        core::h5::write_dataset(t, "c", {63}, c.data());
      },
      RerStorage::kFolded);
  EXPECT_EQ(load_error(nan_c), nan_c.string() + ": tier 1: non-finite values");
}

TEST(RerModelFile, ReaderRefusals) {
  const RerModel m = testing::random_model(2, 3, 4);
  auto replace = [](H5::Group& g, const std::string& name, const std::vector<hsize_t>& dims, const std::vector<double>& v) {
    g.unlink(name);
    core::h5::write_dataset(g, name, dims, v.data());
  };
  const fs::path short_b = edited("short_b", m, [&](H5::Group& root) {
    H5::Group t = root.openGroup("tiers/1");
    replace(t, "ridge_b", {62}, std::vector<double>(62, 0.0));
  });
  EXPECT_EQ(load_error(short_b), short_b.string() + " /tiers/1: dataset 'ridge_b' is 62, not 63");
  const fs::path nan_r = edited("nan_r", m, [&](H5::Group& root) {
    H5::Group t = root.openGroup("tiers/0");
    std::vector<double> r(63 * 4, 0.0);
    r[5] = std::numeric_limits<double>::quiet_NaN();
    replace(t, "ridge_r", {63, 4}, r);
  });
  EXPECT_EQ(load_error(nan_r), nan_r.string() + ": tier 0: non-finite values");
  const fs::path missing_tier = edited("missing_tier", m, [&](H5::Group& root) { root.openGroup("tiers").unlink("1"); });
  EXPECT_EQ(load_error(missing_tier), missing_tier.string() + ": /tiers holds 1 tiers, but the settings say 2");
  const fs::path far = edited("far_offsets", m, [&](H5::Group& root) {
    std::vector<float> o(63 * 2, 25.0f);  // |(25, 25)| > radius 20
    root.unlink("offsets_mm");
    core::h5::write_dataset(root, "offsets_mm", {63, 2}, o.data());
  });
  EXPECT_EQ(load_error(far), far.string() + ": offsets_mm must be finite and within radius_mm 20");
  const fs::path bad_settings = edited("bad_settings", m, [&](H5::Group& root) {
    nlohmann::json s = m.settings.to_json();
    s["cascade"]["step_fraction"] = 1.5;
    root.removeAttr("settings");
    core::h5::write_attribute(root, "settings", s.dump());
  });
  EXPECT_EQ(load_error(bad_settings), bad_settings.string() + " attribute 'settings': cascade.step_fraction must be in (0, 1], not 1.5");
  const fs::path bad_print = edited("bad_print", m, [&](H5::Group& root) {
    root.removeAttr("tracker_fnv1a");
    core::h5::write_attribute(root, "tracker_fnv1a", std::string("xyz"));
  });
  EXPECT_EQ(load_error(bad_print), bad_print.string() + ": fingerprint 'xyz' is not 16 hex digits");
  const fs::path kind = edited("kind", m, [&](H5::Group& root) {
    root.removeAttr("kind");
    core::h5::write_attribute(root, "kind", std::string("cdo-tracker"));
  });
  EXPECT_NE(load_error(kind).find("cdo-tracker"), std::string::npos);
}

TEST(RerSettings, TrackedSamplesAbsentFromOlderModelsReadAsZero) {
  RerSettings s;
  s.perturbation.tracked_samples = 1;
  nlohmann::json j = s.to_json();
  EXPECT_EQ(RerSettings::from_json(j, "m").perturbation.tracked_samples, 1);
  j["perturbation"].erase("tracked_samples");  // a model written before the setting existed
  EXPECT_EQ(RerSettings::from_json(j, "m").perturbation.tracked_samples, 0);
  j["perturbation"]["tracked_samples"] = 2;
  try {
    RerSettings::from_json(j, "m");
    ADD_FAILURE() << "tracked_samples = 2 accepted";
  } catch (const core::Error& e) {
    EXPECT_EQ(std::string(e.what()), "m: perturbation.tracked_samples must be in [0, 1], not 2");
  }
  j["perturbation"].erase("seed");  // every other key stays required
  EXPECT_THROW(RerSettings::from_json(j, "m"), core::Error);
}

TEST(RerModelFile, WriterRefusesSizesThatDisagree) {
  RerModel m = testing::random_model(1, 3, 4);
  m.tiers[0].ridge.b.resize(10);
  EXPECT_THROW(save_rer_model(fs::temp_directory_path() / "rer_file_bad.h5", m), core::Error);
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "rer_file_bad.h5"));
}

TEST(RerFileFingerprint, IsFnv1aOfTheBytes) {
  const fs::path p = fs::temp_directory_path() / "rer_fingerprint.txt";
  std::ofstream(p) << "a";
  EXPECT_EQ(file_fingerprint_fnv1a(p), "af63dc4c8601ec8c");  // FNV-1a 64 of "a"
  EXPECT_THROW(file_fingerprint_fnv1a(fs::temp_directory_path() / "rer_no_such_file"), core::Error);
}

}  // namespace
}  // namespace hf::rer
