#include "eval/prediction_file.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "datasets/physical_limits.hpp"

#include <fmt/format.h>

namespace hf::eval {

namespace {
void check_layout(const datasets::PoseSet& p, const std::string& where) {
  int expected = 0;
  try {
    expected = datasets::benchmark_joints(p.joint_set).layout.size();
  } catch (const core::Error& e) {
    throw core::Error(fmt::format("{}: attribute 'joint_layout': {}", where, e.what()));
  }
  if (p.joint_count != expected)
    throw core::Error(fmt::format("{}: joint set '{}' has {} joints, the predictions {}", where, p.joint_set, expected,
                            p.joint_count));
}
}  // namespace

void write_predictions(const std::filesystem::path& path, const PredictionFile& pf) {
  const datasets::PoseSet& p = pf.poses;
  check_layout(p, path.string());
  core::h5::AtomicFile file(path);
  try {
  H5::Group root = file.file().openGroup("/");
  core::h5::write_attribute(root, "format", std::string(kPredictionsFormat));
  core::h5::write_attribute(root, "format_version", std::int64_t{kPredictionsFormatVersion});
  core::h5::write_attribute(root, "method", pf.method);
  core::h5::write_attribute(root, "joint_layout", p.joint_set);
  datasets::h5::write_camera(root, pf.camera);
  core::h5::write_attribute(root, "frame_count", static_cast<std::int64_t>(p.size()));
  core::h5::write_attribute(root, "fingertips_unordered", std::int64_t{p.fingertips_unordered ? 1 : 0});
  core::h5::write_provenance(root, pf.provenance);
  const hsize_t n = p.size(), j = static_cast<hsize_t>(p.joint_count);
  std::vector<float> xyz(p.xyz_mm.begin(), p.xyz_mm.end());
  const std::vector<hsize_t> chunk3 = {std::max<hsize_t>(1, std::min<hsize_t>(n, 4096)), std::max<hsize_t>(j, 1), 3};
  const std::vector<hsize_t> chunk2 = {chunk3[0], chunk3[1]};
  core::h5::write_dataset(root, "joints_xyz_mm", {n, j, 3}, xyz.data(), n && j ? chunk3 : std::vector<hsize_t>{});
  core::h5::write_dataset(root, "joints_valid", {n, j}, p.valid.data(), n && j ? chunk2 : std::vector<hsize_t>{});
  core::h5::write_string_array(root, "frame_id", p.frame_ids);
  core::h5::write_string_array(root, "sequence", p.sequences);
  core::h5::write_string_array(root, "joint_names", datasets::benchmark_joints(p.joint_set).layout.joint_names());
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write the predictions ({})", path.string(), core::h5::failure_cause(e)));
  }
  file.commit();
}

PredictionFile read_predictions(const std::filesystem::path& path) {
  const std::string where = path.string();
  H5::H5File file = core::h5::open_read(path);
  H5::Group root = file.openGroup("/");
  const std::string format = core::h5::has_attribute(root, "format") ? core::h5::read_string_attribute(root, "format", where) : "";
  if (format != kPredictionsFormat)
    throw core::Error(fmt::format("{}: not a handforge predictions file (attribute format is '{}', expected '{}')", where,
                            format, kPredictionsFormat));
  const std::int64_t version = core::h5::read_int_attribute(root, "format_version", where);
  if (version < 1 || version > kPredictionsFormatVersion)
    throw core::Error(fmt::format("{}: predictions format version {} is not supported (this build reads versions 1 to {})",
                                  where, version, kPredictionsFormatVersion));
  PredictionFile pf;
  pf.method = core::h5::read_string_attribute(root, "method", where);
  pf.camera = datasets::h5::read_camera(root, where);
  pf.provenance = core::h5::read_provenance(root, where);
  datasets::PoseSet& p = pf.poses;
  p.joint_set = core::h5::read_string_attribute(root, "joint_layout", where);
  const auto n = static_cast<std::size_t>(core::h5::read_int_attribute(root, "frame_count", where));
  p.fingertips_unordered =
      core::h5::has_attribute(root, "fingertips_unordered") && core::h5::read_int_attribute(root, "fingertips_unordered", where) != 0;
  std::vector<hsize_t> dims;
  const std::vector<float> xyz = core::h5::read_dataset<float>(root, "joints_xyz_mm", &dims, where);
  if (dims.size() != 3 || dims[0] != n || dims[2] != 3)
    throw core::Error(fmt::format("{}: dataset 'joints_xyz_mm' must be [{}, J, 3]", where, n));
  p.joint_count = static_cast<int>(dims[1]);
  std::vector<hsize_t> vdims;
  p.valid = core::h5::read_dataset<std::uint8_t>(root, "joints_valid", &vdims, where);
  if (vdims != std::vector<hsize_t>{n, dims[1]})
    throw core::Error(fmt::format("{}: dataset 'joints_valid' must be [{}, {}]", where, n, dims[1]));
  p.xyz_mm.assign(xyz.begin(), xyz.end());
  p.frame_ids = core::h5::read_string_array(root, "frame_id", n, where);
  p.sequences = core::h5::read_string_array(root, "sequence", n, where);
  check_layout(p, where);
  if (root.nameExists("joint_names")) {  // format version 2 names the joint set's joints
    const std::vector<std::string>& expected = datasets::benchmark_joints(p.joint_set).layout.joint_names();
    if (core::h5::read_string_array(root, "joint_names", expected.size(), where) != expected)
      throw core::Error(fmt::format("{}: dataset 'joint_names' does not list the joints of joint set '{}' in order", where,
                                    p.joint_set));
  }
  // A joint marked valid is scored: it must be a place a sensor could see (physical_limits.hpp).
  const auto& names = datasets::benchmark_joints(p.joint_set).layout;
  const std::size_t nj = static_cast<std::size_t>(p.joint_count);
  for (std::size_t f = 0; f < n; ++f)
    for (std::size_t j = 0; j < nj; ++j)
      if (p.valid[f * nj + j])
        datasets::check_joint_xyz(Eigen::Map<const Eigen::Vector3d>(p.xyz_mm.data() + (f * nj + j) * 3),
                                  fmt::format("{}: frame {} '{}'", where, f, p.frame_ids[f]),
                                  fmt::format("joints_xyz_mm of {}", names.joint_name(static_cast<int>(j))));
  return pf;
}

}  // namespace hf::eval
