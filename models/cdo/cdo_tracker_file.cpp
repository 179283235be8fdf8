#include "models/cdo/cdo_tracker_file.hpp"

#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "models/model_file.hpp"

#include <cmath>
#include <fmt/format.h>

namespace hf::cdo {

namespace {
void check_extent(double extent_mm, const std::string& where) {
  if (!std::isfinite(extent_mm) || extent_mm <= 0 || extent_mm > 2000)
    throw core::Error(fmt::format("{}: hand_depth_extent_mm must be in (0, 2000], not {}", where, extent_mm));
}
}  // namespace

void save_cdo_tracker(const std::filesystem::path& path, const CdoTrackerModel& m) {
  const std::string where = path.string();
  m.settings.check(where);
  check_extent(m.hand_depth_extent_mm, where);
  core::h5::AtomicFile file(path);
  try {
    H5::Group root = file.file().openGroup("/");
    models::write_model_header(root, {kCdoTrackerKind, kCdoTrackerFormatVersion, m.provenance, m.training_data});
    core::h5::write_attribute(root, "forest_model", std::filesystem::absolute(m.forest_model).lexically_normal().string());
    core::h5::write_attribute(root, "settings", m.settings.to_json().dump());
    core::h5::write_attribute(root, "hand_depth_extent_mm", m.hand_depth_extent_mm);
    core::h5::write_attribute(root, "training_frames", static_cast<std::int64_t>(m.training_frames));
    datasets::h5::write_training_camera(root, m.training_camera);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot write tracker ({})", where, core::h5::failure_cause(e)));
  }
  file.commit();
}

CdoTrackerModel load_cdo_tracker(const std::filesystem::path& path) {
  const std::string where = path.string();
  H5::H5File file = core::h5::open_read(path);
  CdoTrackerModel m;
  try {
    H5::Group root = file.openGroup("/");
    const models::ModelFileHeader header = models::read_model_header(root, path, kCdoTrackerKind, {kCdoTrackerFormatVersion});
    m.provenance = header.provenance;
    m.training_data = header.training_data;
    m.forest_model = core::h5::read_string_attribute(root, "forest_model", where);
    if (m.forest_model.is_relative()) m.forest_model = path.parent_path() / m.forest_model;
    nlohmann::json settings;
    try {
      settings = nlohmann::json::parse(core::h5::read_string_attribute(root, "settings", where));
    } catch (const nlohmann::json::exception& e) {
      throw core::Error(fmt::format("{}: attribute 'settings' is not JSON ({})", where, e.what()));
    }
    m.settings = CdoSettings::from_json(settings, where + " attribute 'settings'");
    m.hand_depth_extent_mm = core::h5::read_double_attribute(root, "hand_depth_extent_mm", where);
    check_extent(m.hand_depth_extent_mm, where);
    if (m.hand_depth_extent_mm != m.settings.segmentation.depth_extent_mm)
      throw core::Error(fmt::format("{}: hand_depth_extent_mm {} differs from the settings' segmentation.depth_extent_mm {}", where,
                                    m.hand_depth_extent_mm, m.settings.segmentation.depth_extent_mm));
    const std::int64_t frames = core::h5::read_int_attribute(root, "training_frames", where);
    if (frames < 1) throw core::Error(fmt::format("{}: training_frames must be at least 1, not {}", where, frames));
    m.training_frames = static_cast<std::uint64_t>(frames);
    m.training_camera = datasets::h5::read_training_camera(root, where);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read tracker ({})", where, core::h5::failure_cause(e)));
  }
  if (!std::filesystem::is_regular_file(m.forest_model))
    throw core::Error(fmt::format("{}: forest_model '{}' is not a file", where, m.forest_model.string()));
  return m;
}

}  // namespace hf::cdo
