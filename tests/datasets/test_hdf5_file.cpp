#include "datasets/core/error.hpp"

#include "datasets/core/hdf5_file.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace hf::datasets {

namespace fs = std::filesystem;

TEST(Hdf5File, AtomicWriteRoundTrip) {
  const fs::path path = fs::temp_directory_path() / "hf_test_roundtrip.h5";
  fs::remove(path);
  std::vector<std::uint16_t> data(6 * 5);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint16_t>(i * 7);
  {
    core::h5::AtomicFile f(path);
    EXPECT_FALSE(fs::exists(path));
    H5::Group root = f.file().openGroup("/");
    core::h5::write_dataset(root, "depth", {6, 5}, data.data(), {3, 5});
    core::h5::write_attribute(root, "name", std::string("pack"));
    core::h5::write_attribute(root, "fx", 240.99);
    core::Provenance p{"test", "0.1.0", "abc", 42, {{"frames", 6}}};
    core::h5::write_provenance(root, p);
    f.commit();
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(fs::path(path.string() + ".tmp")));
  H5::H5File f = core::h5::open_read(path);
  H5::Group root = f.openGroup("/");
  std::vector<hsize_t> dims;
  EXPECT_EQ(core::h5::read_dataset<std::uint16_t>(root, "depth", &dims, path.string()), data);
  EXPECT_EQ(dims, (std::vector<hsize_t>{6, 5}));
  EXPECT_EQ(core::h5::read_string_attribute(root, "name", "x"), "pack");
  EXPECT_DOUBLE_EQ(core::h5::read_double_attribute(root, "fx", "x"), 240.99);
  const core::Provenance p = core::h5::read_provenance(root, "x");
  EXPECT_EQ(p.seed, 42u);
  EXPECT_EQ(p.config["frames"], 6);
  EXPECT_THROW(core::h5::read_dataset<float>(root, "labels", nullptr, path.string()), core::Error);
  fs::remove(path);
}

TEST(Hdf5File, AbandonedWriteLeavesNothing) {
  const fs::path path = fs::temp_directory_path() / "hf_test_abandoned.h5";
  fs::remove(path);
  { core::h5::AtomicFile f(path); }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(fs::path(path.string() + ".tmp")));
}

TEST(Hdf5File, MissingOrCorruptFileNamesIt) {
  const fs::path path = fs::temp_directory_path() / "hf_test_corrupt.h5";
  std::ofstream(path) << "not hdf5";
  try {
    core::h5::open_read(path);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
  fs::remove(path);
  EXPECT_THROW(core::h5::open_read(path), core::Error);
}

}  // namespace hf::datasets
