#include "datasets/dataset_pack.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/forest/hand_parts/hand_part_forest_file.hpp"
#include "models/forest/hand_parts/hand_part_forest_trainer.hpp"
#include "models/model_inspection.hpp"
#include "toy_hand_pack.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <gtest/gtest.h>
#include <iterator>

namespace hf::forest {

namespace fs = std::filesystem;

namespace {
HandPartForest toy_forest() {
  const fs::path pack_path = fs::temp_directory_path() / "hf_forest_file_pack.h5";
  testing::write_toy_hand_pack(pack_path, 6, 9);
  RdfSettings s;
  s.trees = 2, s.max_depth = 8, s.candidate_features = 20, s.pixels_per_image = 200, s.offset_radius_px_m = 20;
  s.seed = 77;
  const datasets::DatasetPack pack(pack_path);
  HandPartForest f = train_hand_part_forest(build_pixel_training_set(pack, s.pixel_sampling(), s.seed), s);
  f.provenance = core::Provenance{"test", "0.1.0", "abc", s.seed, s.to_json()};
  f.training_data = {{"frames", 6}};
  fs::remove(pack_path);
  return f;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string load_error(const fs::path& p) {
  try {
    load_hand_part_forest(p);
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}

// Rewrites one attribute of a group of an existing model file.
template <typename T>
void set_attribute(const fs::path& p, const std::string& group, const std::string& name, T value) {
  H5::H5File f(p.string(), H5F_ACC_RDWR);
  H5::Group g = f.openGroup(group);
  g.removeAttr(name);
  core::h5::write_attribute(g, name, value);
}
template <typename T>
void set_root_attribute(const fs::path& p, const std::string& name, T value) {
  set_attribute(p, "/", name, value);
}

// The file as format version 1 wrote it: no /training_camera.
void make_version_1(const fs::path& p) {
  set_root_attribute(p, "format_version", std::int64_t{1});
  H5::H5File f(p.string(), H5F_ACC_RDWR);
  f.unlink("training_camera");
}
}  // namespace

TEST(HandPartForestFile, RoundTripKeepsEveryTableAndTheTrainingCamera) {
  const HandPartForest f = toy_forest();
  const fs::path p = fs::temp_directory_path() / "hf_forest_rt.h5";
  save_hand_part_forest(p, f);
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
  const HandPartForest g = load_hand_part_forest(p);
  EXPECT_TRUE(g == f);
  EXPECT_EQ(g.settings.to_json(), f.settings.to_json());
  EXPECT_EQ(g.provenance.seed, 77u);
  EXPECT_EQ(g.provenance.git_revision, "abc");
  EXPECT_EQ(g.training_data["frames"], 6);
  ASSERT_TRUE(g.training_camera.has_value());
  EXPECT_EQ(*g.training_camera, datasets::icvl_camera());  // every field, the name and y_up too
  ASSERT_EQ(g.levels.size(), f.levels.size());
  EXPECT_EQ(g.levels[0].size(), f.levels[0].size());
  EXPECT_DOUBLE_EQ(g.levels[0][0].mean_impurity, f.levels[0][0].mean_impurity);
  EXPECT_EQ(g.joints.part_a, f.joints.part_a);
  EXPECT_EQ(g.joints.t, f.joints.t);
  EXPECT_EQ(g.memory_bytes(), f.memory_bytes());
  // Loaded, the forest holds one node table per tree and the sparse leaf table, nothing else.
  std::size_t nodes = 0;
  for (const auto& t : g.trees) nodes += t.split_count();
  EXPECT_TRUE(g.leaf_posterior.empty());
  EXPECT_EQ(g.memory_bytes(), nodes * (sizeof(SplitNode<DepthDifferenceFeature>) + 1) +
                                  g.trees.size() * sizeof(std::int32_t) + g.leaves.memory_bytes());
  EXPECT_LT(g.leaves.memory_bytes(), g.leaf_count() * g.class_count() * sizeof(float));
  EXPECT_EQ(g.dense_leaf_posterior(), f.dense_leaf_posterior());
  // Same forest, same bytes.
  const fs::path q = fs::temp_directory_path() / "hf_forest_rt2.h5";
  save_hand_part_forest(q, g);
  EXPECT_EQ(read_bytes(p), read_bytes(q));
  // /trees lists its members in creation order (h5py's keys(), h5ls): 0, 1, … rather than 0, 1, 10.
  {
    H5::H5File file(p.string(), H5F_ACC_RDONLY);
    H5::Group trees = file.openGroup("trees");
    const hid_t gcpl = H5Gget_create_plist(trees.getId());
    unsigned flags = 0;
    H5Pget_link_creation_order(gcpl, &flags);
    H5Pclose(gcpl);
    EXPECT_EQ(flags, unsigned{H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED});
    // Its version-2 object header holds no modification time (the same forest, the same bytes).
    H5O_info_t info{};
    ASSERT_GE(H5Oget_info_by_name2(file.getId(), "trees", &info, H5O_INFO_TIME, H5P_DEFAULT), 0);
    EXPECT_EQ(info.mtime, 0);
  }
  fs::remove(p);
  fs::remove(q);
}

TEST(HandPartForestFile, WrongVersionKindOrMagicIsAClearError) {
  const HandPartForest f = toy_forest();
  const fs::path p = fs::temp_directory_path() / "hf_forest_bad.h5";
  save_hand_part_forest(p, f);
  set_root_attribute(p, "format_version", std::int64_t{99});
  EXPECT_NE(load_error(p).find("format_version 99 is not supported"), std::string::npos) << load_error(p);
  save_hand_part_forest(p, f);
  set_root_attribute(p, "kind", std::string("lrf"));
  EXPECT_NE(load_error(p).find("model kind 'lrf'"), std::string::npos) << load_error(p);
  save_hand_part_forest(p, f);
  set_root_attribute(p, "magic", std::string("nope"));
  EXPECT_NE(load_error(p).find("not a handforge model file"), std::string::npos) << load_error(p);
  fs::remove(p);
}

TEST(HandPartForestFile, CorruptFilesAreClearErrors) {
  const HandPartForest f = toy_forest();
  const fs::path p = fs::temp_directory_path() / "hf_forest_corrupt.h5";
  save_hand_part_forest(p, f);
  const std::string bytes = read_bytes(p);
  {  // cut short
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  const std::string cut = load_error(p);
  EXPECT_NE(cut.find(p.string()), std::string::npos) << cut;
  {  // not HDF5 at all
    std::ofstream out(p, std::ios::trunc);
    out << "hello\n";
  }
  EXPECT_NE(load_error(p).find("not an HDF5 file"), std::string::npos) << load_error(p);
  EXPECT_NE(load_error(p.string() + ".missing").find("no such file"), std::string::npos);
  // A child reference pointing backwards (a cycle) is refused.
  HandPartForest bad = f;
  ASSERT_GT(bad.trees[0].split_count(), 1u);
  bad.trees[0].nodes[1].child[0] = 0;
  save_hand_part_forest(p, bad);
  EXPECT_NE(load_error(p).find("'left' of node 1 is 0, out of range"), std::string::npos) << load_error(p);
  fs::remove(p);
}

TEST(HandPartForestFile, AHostileTrainingCameraIsAnErrorNamingFileAndField) {
  const HandPartForest f = toy_forest();
  const fs::path p = fs::temp_directory_path() / "hf_forest_camera.h5";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [field, value] : std::vector<std::pair<std::string, double>>{
           {"camera_fx_px", 0.0}, {"camera_fx_px", nan}, {"camera_fy_px", -240.96}, {"camera_fy_px", 1.0 / 0.0}, {"camera_cx_px", nan}}) {
    save_hand_part_forest(p, f);
    set_attribute(p, "/training_camera", field, value);
    const std::string e = load_error(p);
    EXPECT_NE(e.find(p.string()), std::string::npos) << e;
    EXPECT_NE(e.find(field), std::string::npos) << e;
  }
  for (const auto& [field, value] : std::vector<std::pair<std::string, std::int64_t>>{{"camera_width_px", 0}, {"camera_height_px", -1}}) {
    save_hand_part_forest(p, f);
    set_attribute(p, "/training_camera", field, value);
    const std::string e = load_error(p);
    EXPECT_NE(e.find(p.string()), std::string::npos) << e;
    EXPECT_NE(e.find(field), std::string::npos) << e;
  }
  save_hand_part_forest(p, f);
  {
    H5::H5File h(p.string(), H5F_ACC_RDWR);
    h.openGroup("/training_camera").removeAttr("camera_fy_px");
  }
  EXPECT_NE(load_error(p).find("camera_fy_px"), std::string::npos) << load_error(p);
  save_hand_part_forest(p, f);
  {
    H5::H5File h(p.string(), H5F_ACC_RDWR);
    h.unlink("training_camera");
  }
  EXPECT_NE(load_error(p).find("missing group 'training_camera'"), std::string::npos) << load_error(p);
  // Nor is such a camera written, or a forest without one.
  HandPartForest bad = f;
  bad.training_camera->fx_px = -1;
  try {
    save_hand_part_forest(p, bad);
    ADD_FAILURE() << "saved";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'camera_fx_px'"), std::string::npos) << e.what();
  }
  bad.training_camera.reset();
  EXPECT_THROW(save_hand_part_forest(p, bad), core::Error);
  fs::remove(p);
}

TEST(HandPartForestFile, AVersion1FileLoadsWithOneWarningAndItsProbesAreNotRescaled) {
  const HandPartForest f = toy_forest();
  const fs::path p = fs::temp_directory_path() / "hf_forest_v1.h5";
  save_hand_part_forest(p, f);
  make_version_1(p);
  ::testing::internal::CaptureStderr();
  const HandPartForest g = load_hand_part_forest(p);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "warning: " + p.string() + " has no training camera (format version 1); probes are not rescaled\n");
  EXPECT_FALSE(g.training_camera.has_value());
  EXPECT_TRUE(g == f);
  // On any camera a version-1 forest probes as before the ratios: 1000 / I(x) alone.
  EXPECT_EQ(g.probe_ratios_for(datasets::nyu_camera()), ProbeRatios{});
  EXPECT_EQ(f.probe_ratios_for(datasets::nyu_camera()), probe_ratios(datasets::nyu_camera(), datasets::icvl_camera()));
  fs::remove(p);
}

}  // namespace hf::forest

namespace hf::forest {

// hf-train info: the inspector describes any model file from its header and tables alone.
TEST(ModelInspection, DescribesAHandPartForestFromItsFileAlone) {
  const HandPartForest f = toy_forest();
  const fs::path p = fs::temp_directory_path() / "hf_forest_inspect.h5";
  save_hand_part_forest(p, f);
  const models::ModelInspection m = models::inspect_model_file(p);
  EXPECT_EQ(m.header.kind, kHandPartForestKind);
  EXPECT_EQ(m.header.format_version, kHandPartForestFormatVersion);
  EXPECT_EQ(m.header.provenance.git_revision, "abc");
  EXPECT_EQ(m.header.provenance.seed, 77u);
  EXPECT_EQ(m.header.training_data["frames"], 6);
  ASSERT_TRUE(m.training_camera.has_value());
  EXPECT_EQ(*m.training_camera, datasets::icvl_camera());
  EXPECT_EQ(m.attributes["tree_count"], 2);
  EXPECT_EQ(m.attributes["parameters"]["seed"], 77);  // JSON text comes back as JSON
  EXPECT_EQ(m.file_bytes, fs::file_size(p));
  // Per depth, summed over trees: the root level holds one node per tree and every training sample.
  ASSERT_FALSE(m.depth_metrics.empty());
  EXPECT_EQ(m.depth_metrics[0]["depth"], 0);
  EXPECT_EQ(m.depth_metrics[0]["trees"], 2);
  EXPECT_EQ(m.depth_metrics[0]["nodes"], 2);
  std::uint64_t leaves = 0;
  for (const auto& d : m.depth_metrics) leaves += d["leaves"].get<std::uint64_t>();
  EXPECT_EQ(leaves, f.leaf_count());
  // Tables: trees in numeric order, each with its columns and their shapes.
  std::vector<std::string> paths;
  for (const auto& o : m.objects) paths.push_back(o.path);
  const auto at = [&](const std::string& s) { return std::find(paths.begin(), paths.end(), s) - paths.begin(); };
  EXPECT_LT(at("/trees/0"), at("/trees/1"));
  const auto& offsets = m.objects[at("/trees/0/offsets_px_m")];
  EXPECT_TRUE(offsets.dataset);
  EXPECT_EQ(offsets.element, "f32");
  EXPECT_EQ(offsets.dims, (std::vector<std::uint64_t>{f.trees[0].split_count(), 4}));
  const std::string table = models::inspection_table(m);
  EXPECT_NE(table.find("kind            hand-part-rdf (format version 2)"), std::string::npos) << table;
  EXPECT_NE(table.find("/trees/0 .. /trees/1  (2 groups"), std::string::npos) << table;
  EXPECT_EQ(models::inspection_json(m)["training_camera"]["fx_px"], datasets::icvl_camera().fx_px);
  fs::remove(p);
}

TEST(ModelInspection, AFileThatIsNoModelIsAClearError) {
  const fs::path p = fs::temp_directory_path() / "hf_not_a_model.h5";
  { H5::H5File f(p.string(), H5F_ACC_TRUNC); }
  try {
    models::inspect_model_file(p);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a handforge model file"), std::string::npos) << e.what();
  }
  fs::remove(p);
}

}  // namespace hf::forest
