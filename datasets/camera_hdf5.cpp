#include "datasets/camera_hdf5.hpp"

namespace hf::datasets::h5 {

void write_camera(H5::H5Object& obj, const Camera& c) {
  core::h5::write_attribute(obj, "camera_name", c.name);
  core::h5::write_attribute(obj, "camera_fx_px", c.fx_px);
  core::h5::write_attribute(obj, "camera_fy_px", c.fy_px);
  core::h5::write_attribute(obj, "camera_cx_px", c.cx_px);
  core::h5::write_attribute(obj, "camera_cy_px", c.cy_px);
  core::h5::write_attribute(obj, "camera_width_px", std::int64_t{c.width_px});
  core::h5::write_attribute(obj, "camera_height_px", std::int64_t{c.height_px});
  core::h5::write_attribute(obj, "camera_y_up", std::int64_t{c.y_up ? 1 : 0});
}

Camera read_camera(const H5::H5Object& obj, const std::string& where) {
  Camera c;
  c.name = core::h5::read_string_attribute(obj, "camera_name", where);
  c.fx_px = core::h5::read_double_attribute(obj, "camera_fx_px", where);
  c.fy_px = core::h5::read_double_attribute(obj, "camera_fy_px", where);
  c.cx_px = core::h5::read_double_attribute(obj, "camera_cx_px", where);
  c.cy_px = core::h5::read_double_attribute(obj, "camera_cy_px", where);
  c.width_px = static_cast<int>(core::h5::read_int_attribute(obj, "camera_width_px", where));
  c.height_px = static_cast<int>(core::h5::read_int_attribute(obj, "camera_height_px", where));
  c.y_up = core::h5::read_int_attribute(obj, "camera_y_up", where) != 0;
  return c;
}

}  // namespace hf::datasets::h5
