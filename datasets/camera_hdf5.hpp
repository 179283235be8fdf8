#pragma once
// A Camera as HDF5 attributes camera_name, camera_fx_px, camera_fy_px, camera_cx_px, camera_cy_px,
// camera_width_px, camera_height_px, camera_y_up: the same names in packs, predictions and models.
#include "datasets/camera.hpp"
#include "datasets/core/hdf5_file.hpp"

#include <string>

namespace hf::datasets::h5 {

void write_camera(H5::H5Object& obj, const Camera& camera);
Camera read_camera(const H5::H5Object& obj, const std::string& where);

}  // namespace hf::datasets::h5
