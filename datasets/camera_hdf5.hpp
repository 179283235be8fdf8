#pragma once
// A Camera as HDF5 attributes camera_name, camera_fx_px, camera_fy_px, camera_cx_px, camera_cy_px,
// camera_width_px, camera_height_px, camera_y_up: the same names in packs, predictions and models.
#include "datasets/camera.hpp"
#include "datasets/core/hdf5_file.hpp"

#include <string>

namespace hf::datasets::h5 {

void write_camera(H5::H5Object& obj, const Camera& camera);
Camera read_camera(const H5::H5Object& obj, const std::string& where);

// The group /training_camera of every model file: the camera its training data was seen with.
void write_training_camera(H5::Group& root, const Camera& camera);
// Throws hf::core::Error "<where>: missing group 'training_camera'", or read_camera's line naming
// "<where>: training_camera" and the field.
Camera read_training_camera(const H5::Group& root, const std::string& where);

}  // namespace hf::datasets::h5
