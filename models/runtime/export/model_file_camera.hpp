#pragma once
// What the exporter reads from a hand-part model file beside the forest itself: its format version
// and, from version 2 on (issue 9), the group /training_camera with the attributes
// datasets::h5::write_camera writes. Read directly from the file, so that the export works on
// models written before and after the forest recorded its camera.
#include "datasets/camera.hpp"

#include <filesystem>
#include <optional>

namespace hf::runtime {

int model_format_version(const std::filesystem::path& model);
// The training camera, or nothing for a file without /training_camera (a version-1 model).
std::optional<datasets::Camera> model_training_camera(const std::filesystem::path& model);

}  // namespace hf::runtime
