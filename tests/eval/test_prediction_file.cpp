// handforge HDF5 predictions: round trip, same bytes for the same input, one-line errors.
#include "datasets/benchmark_layouts.hpp"

#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "datasets/hdf5_signature.hpp"
#include "eval/prediction_file.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <limits>

namespace hf::eval {
namespace {

namespace fs = std::filesystem;

PredictionFile sample() {
  PredictionFile pf;
  pf.method = "forest-v1";
  pf.camera = datasets::icvl_camera();
  pf.poses.joint_set = "icvl";
  pf.poses.resize(3, 16);
  for (std::size_t k = 0; k < pf.poses.xyz_mm.size(); ++k) pf.poses.xyz_mm[k] = 0.25 * static_cast<double>(k);
  for (std::size_t k = 0; k < pf.poses.valid.size(); ++k) pf.poses.valid[k] = k % 7 ? 1 : 0;
  pf.poses.frame_ids = {"test_seq_1/image_0000.png", "test_seq_1/image_0001.png", "test_seq_2/image_0000.png"};
  pf.poses.sequences = {"test_seq_1", "test_seq_1", "test_seq_2"};
  pf.provenance = core::Provenance{"hf-predict", "0.1.0", "abc", 7, {{"model", "m.h5"}}};
  return pf;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PredictionFile, RoundTrip) {
  const fs::path p = fs::temp_directory_path() / "hf_eval_pred.h5";
  const PredictionFile pf = sample();
  write_predictions(p, pf);
  EXPECT_TRUE(datasets::is_hdf5_file(p));
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
  const PredictionFile r = read_predictions(p);
  EXPECT_EQ(r.method, "forest-v1");
  EXPECT_EQ(r.camera, pf.camera);
  EXPECT_EQ(r.poses.joint_set, "icvl");
  EXPECT_EQ(r.poses.joint_count, 16);
  EXPECT_EQ(r.poses.xyz_mm, pf.poses.xyz_mm);  // quarter millimetres are exact in float32
  EXPECT_EQ(r.poses.valid, pf.poses.valid);
  EXPECT_EQ(r.poses.frame_ids, pf.poses.frame_ids);
  EXPECT_EQ(r.poses.sequences, pf.poses.sequences);
  EXPECT_EQ(r.provenance.seed, 7u);
  EXPECT_EQ(r.provenance.config["model"], "m.h5");
  EXPECT_FALSE(r.poses.fingertips_unordered);
  PredictionFile tips = sample();
  tips.poses.fingertips_unordered = true;
  write_predictions(p, tips);
  EXPECT_TRUE(read_predictions(p).poses.fingertips_unordered);
}

TEST(PredictionFile, NamesAreStringArraysAndVersionOneStillReads) {
  const fs::path p = fs::temp_directory_path() / "hf_eval_pred_v1.h5";
  const PredictionFile pf = sample();
  write_predictions(p, pf);
  {
    H5::H5File file(p.string(), H5F_ACC_RDWR);
    H5::Group root = file.openGroup("/");
    EXPECT_EQ(core::h5::read_int_attribute(root, "format_version", "pred"), 2);
    EXPECT_EQ(core::h5::read_string_array(root, "joint_names", 16, "pred"), datasets::benchmark_joints("icvl").layout.joint_names());
    // Version 1: the names joined by '\n' as uint8 bytes, no joint_names.
    for (const char* name : {"frame_id", "sequence", "joint_names"}) root.unlink(name);
    const std::string ids = "test_seq_1/image_0000.png\ntest_seq_1/image_0001.png\ntest_seq_2/image_0000.png";
    const std::string seqs = "test_seq_1\ntest_seq_1\ntest_seq_2";
    core::h5::write_dataset(root, "frame_id", {ids.size()}, reinterpret_cast<const std::uint8_t*>(ids.data()));
    core::h5::write_dataset(root, "sequence", {seqs.size()}, reinterpret_cast<const std::uint8_t*>(seqs.data()));
    root.removeAttr("format_version");
    core::h5::write_attribute(root, "format_version", std::int64_t{1});
  }
  const PredictionFile r = read_predictions(p);
  EXPECT_EQ(r.poses.frame_ids, pf.poses.frame_ids);
  EXPECT_EQ(r.poses.sequences, pf.poses.sequences);
  {
    H5::H5File file(p.string(), H5F_ACC_RDWR);
    H5::Group root = file.openGroup("/");
    root.removeAttr("format_version");
    core::h5::write_attribute(root, "format_version", std::int64_t{3});
  }
  EXPECT_THROW(read_predictions(p), core::Error);
  fs::remove(p);
}

TEST(PredictionFile, SameInputSameBytes) {
  const fs::path a = fs::temp_directory_path() / "hf_eval_pred_a.h5", b = fs::temp_directory_path() / "hf_eval_pred_b.h5";
  write_predictions(a, sample());
  write_predictions(b, sample());
  EXPECT_EQ(bytes(a), bytes(b));
}

TEST(PredictionFile, ImpossibleJointsAndCamerasNameFrameAndField) {
  const fs::path p = fs::temp_directory_path() / "hf_eval_pred_values.h5";
  const auto error = [&](const PredictionFile& pf) {
    write_predictions(p, pf);
    try {
      read_predictions(p);
    } catch (const core::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  PredictionFile pf = sample();
  pf.poses.xyz_mm[3 * 17] = std::numeric_limits<double>::quiet_NaN();  // frame 1, joint 1: valid
  EXPECT_EQ(error(pf), p.string() + ": frame 1 'test_seq_1/image_0001.png': joints_xyz_mm of " +
                           datasets::benchmark_joints("icvl").layout.joint_name(1) + " x is nan, outside [-10000, 10000] mm");
  pf = sample();
  pf.poses.xyz_mm[3 * 17 + 2] = 0;  // a joint at the camera
  EXPECT_NE(error(pf).find("z is 0, outside (0, 10000] mm"), std::string::npos);
  pf = sample();
  pf.poses.valid[17] = 0;  // the same value on a joint marked missing is not read
  pf.poses.xyz_mm[3 * 17] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error(pf), "");
  pf = sample();
  pf.camera.fx_px = 0;
  EXPECT_EQ(error(pf), p.string() + ": camera_fx_px is 0, outside (0, 100000] px");
}

TEST(PredictionFile, WrongJointCountAndForeignFilesAreErrors) {
  PredictionFile pf = sample();
  pf.poses.joint_set = "nyu14";
  EXPECT_THROW(write_predictions(fs::temp_directory_path() / "hf_eval_bad.h5", pf), core::Error);
  const fs::path other = fs::temp_directory_path() / "hf_eval_other.h5";
  {
    core::h5::AtomicFile f(other);
    H5::Group root = f.file().openGroup("/");
    core::h5::write_attribute(root, "format", std::string("handforge-pack"));
    f.commit();
  }
  try {
    read_predictions(other);
    FAIL() << "no error";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a handforge predictions file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(other.string()), std::string::npos);
  }
}

}  // namespace
}  // namespace hf::eval
