#include "models/runtime/export/model_file_camera.hpp"

#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"

#include <fmt/format.h>

namespace hf::runtime {

int model_format_version(const std::filesystem::path& model) {
  const H5::H5File file = core::h5::open_read(model);
  return static_cast<int>(core::h5::read_int_attribute(file.openGroup("/"), "format_version", model.string()));
}

std::optional<datasets::Camera> model_training_camera(const std::filesystem::path& model) {
  const H5::H5File file = core::h5::open_read(model);
  try {
    if (!file.nameExists("training_camera")) return std::nullopt;
    return datasets::h5::read_camera(file.openGroup("training_camera"), model.string() + ": /training_camera");
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read /training_camera ({})", model.string(), e.getDetailMsg()));
  }
}

}  // namespace hf::runtime
