#include "datasets/camera_hdf5.hpp"

#include "datasets/core/error.hpp"
#include "datasets/physical_limits.hpp"

#include <fmt/format.h>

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

namespace {
// An image side as stored (int64), checked before it is narrowed to int so that no value wraps into range.
int read_side_px(const H5::H5Object& obj, const char* name, const std::string& where) {
  const std::int64_t v = core::h5::read_int_attribute(obj, name, where);
  if (v < 1 || v > kMaxImageSidePx) throw core::Error(fmt::format("{}: {} is {}, outside [1, {}] px", where, name, v, kMaxImageSidePx));
  return static_cast<int>(v);
}
}  // namespace

// Checked against the physical limits: a camera that cannot be (fx 0 or NaN, a principal point off the
// image) is an error naming the file and the attribute, never a pack that "passes".
Camera read_camera(const H5::H5Object& obj, const std::string& where) {
  Camera c;
  c.name = core::h5::read_string_attribute(obj, "camera_name", where);
  c.fx_px = core::h5::read_double_attribute(obj, "camera_fx_px", where);
  c.fy_px = core::h5::read_double_attribute(obj, "camera_fy_px", where);
  c.cx_px = core::h5::read_double_attribute(obj, "camera_cx_px", where);
  c.cy_px = core::h5::read_double_attribute(obj, "camera_cy_px", where);
  c.width_px = read_side_px(obj, "camera_width_px", where);
  c.height_px = read_side_px(obj, "camera_height_px", where);
  c.y_up = core::h5::read_int_attribute(obj, "camera_y_up", where) != 0;
  check_camera(c, where);
  return c;
}

void write_training_camera(H5::Group& root, const Camera& camera) {
  H5::Group group = root.createGroup("training_camera");
  write_camera(group, camera);
}

Camera read_training_camera(const H5::Group& root, const std::string& where) {
  if (!root.nameExists("training_camera")) throw core::Error(fmt::format("{}: missing group 'training_camera'", where));
  return read_camera(root.openGroup("training_camera"), where + ": training_camera");
}

}  // namespace hf::datasets::h5
