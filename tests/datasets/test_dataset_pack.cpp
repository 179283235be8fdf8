#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "datasets/dataset_pack.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <omp.h>
#include <iterator>
#include <limits>

namespace hf::datasets {

namespace fs = std::filesystem;

namespace {
Frame make_frame(int i, bool parts) {
  Frame f;
  f.id = "seq/" + std::to_string(i);
  f.sequence.assign(1, i < 2 ? 'a' : 'b');  // not operator=(const char*): GCC 12 -Wrestrict false positive when inlined
  f.camera = icvl_camera();
  f.depth = DepthImage(320, 240);
  for (int v = 100; v < 140; ++v)
    for (int u = 150; u < 180; ++u) f.depth.set(u, v, 400.0f + i + u % 7);
  f.layout = &benchmark_joints("icvl").layout;
  f.joints = JointPositions(16);
  for (int j = 0; j < 16; ++j) f.joints.set(j, Eigen::Vector3d(j - 8.0, 2.0 * j, 400 + i));
  f.joints.valid[3] = 0;
  if (parts) {
    f.parts = PartLabelImage{320, 240, std::vector<std::uint8_t>(320 * 240, 17)};
    f.parts->labels[120 * 320 + 160] = 5;
  }
  return f;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_pack(const fs::path& path, int n, ChunkEncoder encoder = ChunkEncoder::kRunLength) {
  PackHeader h{icvl_camera(), "icvl", {"a", "b"}, true, core::Provenance{"test", "1", "rev", 7, {{"k", 1}}}, encoder};
  DatasetPackWriter w(path, h);
  for (int i = 0; i < n; ++i) {
    const std::vector<double> pose = {0.5 * i, -1.0};
    w.append(make_frame(i, true), pose);
  }
  w.commit();
}
}  // namespace

namespace {
// Rewrites a version-2 pack as version 1 wrote it: frame_id and sequence as uint8 bytes of the
// names joined by '\n', no joint_names, format_version 1.
void downgrade_to_version_1(const fs::path& path, const std::vector<std::string>& ids, const std::vector<std::string>& seqs) {
  H5::H5File file(path.string(), H5F_ACC_RDWR);
  H5::Group root = file.openGroup("/");
  for (const char* name : {"frame_id", "sequence", "joint_names"}) root.unlink(name);
  const auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) s += '\n';
      s += v[i];
    }
    return s;
  };
  for (const auto& [name, values] : {std::pair{"frame_id", ids}, std::pair{"sequence", seqs}}) {
    const std::string s = joined(values);
    core::h5::write_dataset(root, name, {s.size()}, reinterpret_cast<const std::uint8_t*>(s.data()));
  }
  root.removeAttr("format_version");
  core::h5::write_attribute(root, "format_version", std::int64_t{1});
}
}  // namespace

TEST(DatasetPack, NamesAreStringArraysAndVersionOneStillReads) {
  const fs::path path = fs::temp_directory_path() / "hf_pack_string_names.h5";
  write_pack(path, 4);
  {
    H5::H5File file(path.string(), H5F_ACC_RDONLY);
    H5::Group root = file.openGroup("/");
    EXPECT_EQ(core::h5::read_int_attribute(root, "format_version", "pack"), 2);
    for (const char* name : {"frame_id", "sequence", "joint_names"})
      EXPECT_EQ(root.openDataSet(name).getTypeClass(), H5T_STRING) << name;
    EXPECT_EQ(core::h5::read_string_array(root, "joint_names", 16, "pack"), benchmark_joints("icvl").layout.joint_names());
    EXPECT_EQ(core::h5::read_string_array(root, "frame_id", 4, "pack"),
              (std::vector<std::string>{"seq/0", "seq/1", "seq/2", "seq/3"}));
    // No timestamps in their object headers: packs written a second apart must be the same bytes
    // (they were not, 1 run in 15, before the string arrays switched time tracking off).
    for (const char* name : {"frame_id", "sequence", "joint_names", "depth_mm"}) {
      H5O_info_t info{};
      ASSERT_GE(H5Oget_info_by_name2(file.getId(), name, &info, H5O_INFO_TIME, H5P_DEFAULT), 0) << name;
      EXPECT_EQ(info.mtime, 0) << name;
      EXPECT_EQ(info.ctime, 0) << name;
    }
  }
  downgrade_to_version_1(path, {"seq/0", "seq/1", "seq/2", "seq/3"}, {"a", "a", "b", "b"});
  const DatasetPack pack(path);
  ASSERT_EQ(pack.size(), 4u);
  EXPECT_EQ(pack.load(3).id, "seq/3");
  EXPECT_EQ(pack.load(1).sequence, "a");
  EXPECT_EQ(pack.load(2).sequence, "b");
  fs::remove(path);
}

TEST(DatasetPack, RefusesJointNamesOtherThanItsLayouts) {
  const fs::path path = fs::temp_directory_path() / "hf_pack_bad_joint_names.h5";
  write_pack(path, 2);
  {
    H5::H5File file(path.string(), H5F_ACC_RDWR);
    H5::Group root = file.openGroup("/");
    root.unlink("joint_names");
    std::vector<std::string> names = benchmark_joints("icvl").layout.joint_names();
    std::swap(names[1], names[2]);
    core::h5::write_string_array(root, "joint_names", names);
  }
  try {
    const DatasetPack pack(path);
    ADD_FAILURE() << "a pack whose joint_names disagree with its layout was read";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'joint_names' does not list the joints of layout 'icvl'"), std::string::npos) << e.what();
  }
  {
    H5::H5File file(path.string(), H5F_ACC_RDWR);
    H5::Group root = file.openGroup("/");
    root.unlink("frame_id");
    core::h5::write_string_array(root, "frame_id", {"only one"});
  }
  try {
    const DatasetPack pack(path);
    ADD_FAILURE() << "a pack with one frame id for two frames was read";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'frame_id' holds 1 names, 2 expected"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(DatasetPack, RoundTrip) {
  const fs::path path = fs::temp_directory_path() / "hf_pack_roundtrip.h5";
  write_pack(path, 4);
  const DatasetPack pack(path);
  ASSERT_EQ(pack.size(), 4u);
  EXPECT_EQ(pack.camera(), icvl_camera());
  EXPECT_EQ(pack.layout().name(), "icvl");
  EXPECT_TRUE(pack.has_parts());
  EXPECT_EQ(pack.header().provenance.seed, 7u);
  EXPECT_EQ(pack.header().provenance.config["k"], 1);
  const Frame f = pack.load(2);
  const Frame expected = make_frame(2, true);
  EXPECT_EQ(f.id, "seq/2");
  EXPECT_EQ(f.sequence, "b");
  EXPECT_EQ(f.depth.valid_count(), expected.depth.valid_count());
  EXPECT_FLOAT_EQ(f.depth.depth_mm(160, 120), expected.depth.depth_mm(160, 120));
  EXPECT_FALSE(f.depth.valid(0, 0));
  EXPECT_EQ(f.joints.valid, expected.joints.valid);
  EXPECT_NEAR((f.joints.xyz_mm.col(5) - expected.joints.xyz_mm.col(5)).norm(), 0.0, 1e-4);
  EXPECT_EQ(f.parts->at(160, 120), 5);
  EXPECT_EQ(pack.pose(3), (std::vector<double>{1.5, -1.0}));
  const JointPositions c = canonical_joints(pack.load(1));
  EXPECT_TRUE(c.valid[canonical::kIndexTip]);
  EXPECT_FALSE(c.valid[canonical::kIndexDip]);
  fs::remove(path);
}

TEST(DatasetPack, SameInputSameBytes) {
  const fs::path a = fs::temp_directory_path() / "hf_pack_a.h5", b = fs::temp_directory_path() / "hf_pack_b.h5";
  write_pack(a, 3);
  write_pack(b, 3);
  EXPECT_EQ(read_bytes(a), read_bytes(b));
  fs::remove(a);
  fs::remove(b);
}

// The chunks the writer deflates itself (libdeflate, in worker threads) are what HDF5's own
// shuffle + deflate pipeline stores: read through the library's filters (as h5py reads), every
// pixel and label comes back. 258 frames pass the joints' 256-row chunk, which the writer holds in
// memory until it is full: rows on both sides of it read back.
TEST(DatasetPack, StockFiltersReadTheWritersChunks) {
  for (const ChunkEncoder encoder : {ChunkEncoder::kRunLength, ChunkEncoder::kLibdeflate}) {
  SCOPED_TRACE(chunk_encoder_name(encoder));
  const fs::path path = fs::temp_directory_path() / "hf_pack_stock.h5";
  constexpr int n = 258;
  write_pack(path, n, encoder);
  const H5::H5File file(path.string(), H5F_ACC_RDONLY);
  const H5::Group root = file.openGroup("/");
  std::vector<hsize_t> dims;
  const std::vector<std::uint16_t> depth = core::h5::read_dataset<std::uint16_t>(root, "depth_mm", &dims, "test");
  ASSERT_EQ(dims, (std::vector<hsize_t>{n, 240, 320}));
  const std::vector<std::uint8_t> parts = core::h5::read_dataset<std::uint8_t>(root, "parts", &dims, "test");
  const std::vector<float> xyz = core::h5::read_dataset<float>(root, "joints_xyz_mm", &dims, "test");
  ASSERT_EQ(dims, (std::vector<hsize_t>{n, 16, 3}));
  const std::vector<float> pose = core::h5::read_dataset<float>(root, "pose", &dims, "test");
  ASSERT_EQ(dims, (std::vector<hsize_t>{n, 2}));
  for (int i : {0, 1, 255, 256, 257}) {
    const Frame f = make_frame(i, true);
    const std::vector<std::uint16_t> raw = f.depth.to_raw_mm(0);
    EXPECT_TRUE(std::equal(raw.begin(), raw.end(), depth.begin() + static_cast<std::ptrdiff_t>(i) * 320 * 240)) << "frame " << i;
    EXPECT_TRUE(std::equal(f.parts->labels.begin(), f.parts->labels.end(), parts.begin() + static_cast<std::ptrdiff_t>(i) * 320 * 240));
    EXPECT_FLOAT_EQ(xyz[(i * 16 + 5) * 3 + 2], 400.0f + i);
    EXPECT_FLOAT_EQ(pose[i * 2], 0.5f * i);
  }
  fs::remove(path);
  }
}

// The writer rounds depth to whole millimetres as DepthImage::to_raw_mm(0) does, at the halves,
// just below them, at the ends of the 16-bit range and for values no sensor gives (negative, NaN,
// infinite); a pack read back gives those values, whichever encoder wrote it.
TEST(DatasetPack, DepthRoundsAsToRawMm) {
  const std::vector<float> values = {0.0f, 0.25f, 0.49999997f, 0.5f, 0.5000001f, 0.99f, 1.0f, 1.49999988f, 1.5f, 2.5f,
                                     400.5f, 400.49997f, 1234.567f, 65534.0f, 65534.49f, 65534.5f, 65535.0f, 70000.0f,
                                     -3.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()};
  Frame f = make_frame(0, true);
  for (std::size_t k = 0; k < values.size(); ++k) f.depth.set(static_cast<int>(k), 10, values[k]);
  const std::vector<std::uint16_t> expected = f.depth.to_raw_mm(0);
  for (const ChunkEncoder encoder : {ChunkEncoder::kRunLength, ChunkEncoder::kLibdeflate}) {
    const fs::path path = fs::temp_directory_path() / "hf_pack_rounding.h5";
    {
      DatasetPackWriter w(path, PackHeader{icvl_camera(), "icvl", {}, true, core::Provenance{"test"}, encoder});
      w.append(f);
      w.commit();
    }
    const Frame back = DatasetPack(path).load(0);
    EXPECT_EQ(back.depth.to_raw_mm(0), expected) << chunk_encoder_name(encoder);
    EXPECT_EQ(back.depth.depth_mm(8, 10), 2.0f);   // 1.5 rounds up
    EXPECT_EQ(back.depth.depth_mm(10, 10), 401.0f);  // 400.5 away from zero
    EXPECT_FALSE(back.depth.valid(2, 10));           // 0.49999997 rounds to 0: invalid
    fs::remove(path);
  }
}

TEST(DatasetPack, ChunkEncoderNames) {
  EXPECT_EQ(chunk_encoder_from_name("run-length"), ChunkEncoder::kRunLength);
  EXPECT_EQ(chunk_encoder_from_name("libdeflate"), ChunkEncoder::kLibdeflate);
  EXPECT_STREQ(chunk_encoder_name(ChunkEncoder::kLibdeflate), "libdeflate");
  EXPECT_THROW(chunk_encoder_from_name("lz4"), core::Error);
}

TEST(DatasetPack, ParallelLoadsAgree) {
  const fs::path path = fs::temp_directory_path() / "hf_pack_parallel.h5";
  write_pack(path, 8);
  const DatasetPack pack(path);
  std::vector<std::size_t> valid(8);
#pragma omp parallel for num_threads(2)
  for (int i = 0; i < 8; ++i) valid[i] = pack.load(i).depth.valid_count();
  for (int i = 0; i < 8; ++i) EXPECT_EQ(valid[i], make_frame(i, false).depth.valid_count());
  fs::remove(path);
}

TEST(DatasetPack, ErrorsNameTheFile) {
  const fs::path path = fs::temp_directory_path() / "hf_pack_errors.h5";
  {
    PackHeader h{icvl_camera(), "icvl", {}, true, {}};
    DatasetPackWriter w(path, h);
    Frame f = make_frame(0, false);
    EXPECT_THROW(w.append(f), core::Error);  // parts missing
    f = make_frame(0, true);
    f.joints = JointPositions(21);
    EXPECT_THROW(w.append(f), core::Error);  // wrong joint count
    // destroyed without commit: nothing left behind
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(fs::path(path.string() + ".tmp")));
  std::ofstream(path) << "nope";
  try {
    DatasetPack p(path);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
  fs::remove(path);
}

}  // namespace hf::datasets
