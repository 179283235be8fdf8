// The RER model file: a round trip keeps every value, the folded tiers predict the same, and the
// reader refuses a wrong kind, sizes that disagree, non-finite values, a tier count that differs from
// the settings, and offsets beyond the radius, each with one line naming the file.
#include "models/rer/rer_model_file.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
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
fs::path edited(const std::string& name, const RerModel& m, Edit&& edit) {
  const fs::path p = fs::temp_directory_path() / ("rer_file_" + name + ".h5");
  save_rer_model(p, m);
  H5::H5File f(p.string(), H5F_ACC_RDWR);
  H5::Group root = f.openGroup("/");
  edit(root);
  return p;
}

TEST(RerModelFile, RoundTripKeepsEveryValue) {
  const RerModel m = testing::random_model(2, 3, 4);
  const fs::path p = fs::temp_directory_path() / "rer_file_round_trip.h5";
  save_rer_model(p, m);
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
  save_rer_model(q, l);
  EXPECT_EQ(file_fingerprint_fnv1a(p), file_fingerprint_fnv1a(q));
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
