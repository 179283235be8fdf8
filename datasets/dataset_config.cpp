#include "datasets/dataset_config.hpp"

#include "datasets/core/error.hpp"
#include "datasets/label_text.hpp"
#include "datasets/physical_limits.hpp"

#include <fmt/format.h>
#include <functional>
#include <map>
#include "datasets/core/toml_settings.hpp"

#include <toml++/toml.h>

namespace hf::datasets {

namespace {
using Setter = core::TomlSetter;
}  // namespace

DatasetConfig parse_dataset_config(std::string_view text, const std::string& file) {
  DatasetConfig c;
  DatasetOptions& o = c.options;
  std::string root, preset_name;
  Camera intrinsics;
  bool has_intrinsics = false;
  ImageSequenceOptions& seq = o.image_sequence;
  const std::map<std::string, Setter> setters = {
      {"dataset", core::toml_into::string(c.dataset)},
      {"root", core::toml_into::string(root)},
      {"split", core::toml_into::string(o.split)},
      {"subset", core::toml_into::string(o.subset)},
      {"sequences", core::toml_into::strings(o.sequences)},
      {"labels_only", core::toml_into::boolean(o.labels_only)},
      {"camera", core::toml_into::string(preset_name)},
      {"camera_intrinsics.fx_px", core::toml_into::real(intrinsics.fx_px, 0, kMaxFocalPx, true)},
      {"camera_intrinsics.fy_px", core::toml_into::real(intrinsics.fy_px, 0, kMaxFocalPx, true)},
      {"camera_intrinsics.cx_px", core::toml_into::real(intrinsics.cx_px, 0, kMaxImageSidePx)},
      {"camera_intrinsics.cy_px", core::toml_into::real(intrinsics.cy_px, 0, kMaxImageSidePx)},
      {"camera_intrinsics.width_px", core::toml_into::integer(intrinsics.width_px, 1, kMaxImageSidePx)},
      {"camera_intrinsics.height_px", core::toml_into::integer(intrinsics.height_px, 1, kMaxImageSidePx)},
      {"camera_intrinsics.y_up", core::toml_into::boolean(intrinsics.y_up)},
      {"icvl.skip_malformed_lines", core::toml_into::boolean(o.icvl.skip_malformed_lines)},
      {"nyu.kinect", core::toml_into::integer(o.nyu.kinect, 1, 3)},
      {"nyu.joint_set", core::toml_into::string(o.nyu.joint_set)},
      {"nyu.joint_source", core::toml_into::string(o.nyu.joint_source)},
      {"nyu.max_label_disagreement_mm", core::toml_into::real(o.nyu.max_label_disagreement_mm, 0, 1000)},
      {"cvar.fold", core::toml_into::integer(o.cvar.fold, 0, kMaxCvarFoldCount - 1)},
      {"cvar.fold_count", core::toml_into::integer(o.cvar.fold_count, 2, kMaxCvarFoldCount)},
      {"dexter1.mirror_x", core::toml_into::boolean(o.dexter1.mirror_x)},
      {"dexter1.background_mm", core::toml_into::real(o.dexter1.background_mm, 0, kMaxDepthMm, true)},
      {"image_sequence.name", core::toml_into::string(seq.name)},
      {"image_sequence.depth_pattern", core::toml_into::string(seq.depth_pattern)},
      {"image_sequence.labels_pattern", core::toml_into::string(seq.labels_pattern)},
      {"image_sequence.labels_required", core::toml_into::boolean(seq.labels_required)},
      {"image_sequence.depth_scale_mm", core::toml_into::real(seq.depth_scale_mm, 0, 10, true)},
      {"image_sequence.max_valid_mm", core::toml_into::real(seq.max_valid_mm, 0, 1e9, true)},
      {"image_sequence.joints_file", core::toml_into::string(seq.joints_file)},
      {"image_sequence.joint_layout", core::toml_into::string(seq.joint_layout)},
      {"image_sequence.joints_uvd", core::toml_into::boolean(seq.joints_uvd)},
      {"image_sequence.unmapped_colour_part", core::toml_into::integer(seq.unmapped_colour_part, 0, 255)},
      {"image_sequence.invalid_raw",
       [&seq](const toml::node& n, const std::string& at) {
         const toml::array* a = n.as_array();
         if (!a) core::toml_into::wrong_type(at, "an array of raw values in [0, 65535]");
         seq.invalid_raw.clear();
         for (const toml::node& e : *a) {
           if (!e.is_integer() || *e.value<long long>() < 0 || *e.value<long long>() > 65535)
             core::toml_into::wrong_type(at, "an array of raw values in [0, 65535]");
           seq.invalid_raw.push_back(static_cast<std::uint16_t>(*e.value<long long>()));
         }
       }},
      {"image_sequence.label_colours",
       [&seq](const toml::node& n, const std::string& at) {
         const toml::array* a = n.as_array();
         if (!a) core::toml_into::wrong_type(at, "an array of [r, g, b, part] entries in [0, 255]");
         seq.label_colours.clear();
         for (const toml::node& e : *a) {
           const toml::array* q = e.as_array();
           if (!q || q->size() != 4) core::toml_into::wrong_type(at, "an array of [r, g, b, part] entries in [0, 255]");
           std::array<std::uint8_t, 4> v{};
           for (std::size_t k = 0; k < 4; ++k) {
             const toml::node& x = *q->get(k);
             if (!x.is_integer() || *x.value<long long>() < 0 || *x.value<long long>() > 255)
               core::toml_into::wrong_type(at, "an array of [r, g, b, part] entries in [0, 255]");
             v[k] = static_cast<std::uint8_t>(*x.value<long long>());
           }
           seq.label_colours.push_back({v[0], v[1], v[2], v[3]});
         }
       }},
  };
  toml::table table;
  try {
    table = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw core::Error(fmt::format("{}:{}: {}", file, e.source().begin.line, e.description()));
  }
  core::apply_toml_settings(table, file, setters, [&](const std::string& name) {
    if (name == "camera_intrinsics") has_intrinsics = true;
  });
  c.root = root;
  if (!preset_name.empty()) o.camera = camera_preset(preset_name);
  if (has_intrinsics) {
    if (intrinsics.fx_px <= 0 || intrinsics.fy_px <= 0 || intrinsics.width_px <= 0 || intrinsics.height_px <= 0)
      throw core::Error(fmt::format("{}: [camera_intrinsics] needs positive fx_px, fy_px, width_px and height_px", file));
    check_camera(intrinsics, file + ": [camera_intrinsics]");
    intrinsics.name = "custom";
    o.camera = intrinsics;
  }
  return c;
}

DatasetConfig read_dataset_config(const std::filesystem::path& path) {
  return parse_dataset_config(read_text_file(path), path.string());
}

}  // namespace hf::datasets
