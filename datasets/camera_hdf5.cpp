#include "datasets/camera_hdf5.hpp"

namespace hf::h5 {

void write_camera(H5::H5Object& obj, const Camera& c) {
  write_attribute(obj, "camera_name", c.name);
  write_attribute(obj, "camera_fx_px", c.fx_px);
  write_attribute(obj, "camera_fy_px", c.fy_px);
  write_attribute(obj, "camera_cx_px", c.cx_px);
  write_attribute(obj, "camera_cy_px", c.cy_px);
  write_attribute(obj, "camera_width_px", std::int64_t{c.width_px});
  write_attribute(obj, "camera_height_px", std::int64_t{c.height_px});
  write_attribute(obj, "camera_y_up", std::int64_t{c.y_up ? 1 : 0});
}

Camera read_camera(const H5::H5Object& obj, const std::string& where) {
  Camera c;
  c.name = read_string_attribute(obj, "camera_name", where);
  c.fx_px = read_double_attribute(obj, "camera_fx_px", where);
  c.fy_px = read_double_attribute(obj, "camera_fy_px", where);
  c.cx_px = read_double_attribute(obj, "camera_cx_px", where);
  c.cy_px = read_double_attribute(obj, "camera_cy_px", where);
  c.width_px = static_cast<int>(read_int_attribute(obj, "camera_width_px", where));
  c.height_px = static_cast<int>(read_int_attribute(obj, "camera_height_px", where));
  c.y_up = read_int_attribute(obj, "camera_y_up", where) != 0;
  return c;
}

}  // namespace hf::h5
