#include "datasets/dataset_config.hpp"

#include "datasets/error.hpp"
#include "datasets/label_text.hpp"

#include <fmt/format.h>
#include <functional>
#include <map>
#include "datasets/toml_settings.hpp"

#include <toml++/toml.h>

namespace hf {

namespace {

using Setter = TomlSetter;

[[noreturn]] void wrong_type(const std::string& at, const char* expected) {
  throw Error(fmt::format("{} must be {}", at, expected));
}

Setter string_into(std::string& out) {
  return [&out](const toml::node& n, const std::string& at) {
    const auto v = n.value<std::string>();
    if (!v) wrong_type(at, "a string");
    out = *v;
  };
}
Setter bool_into(bool& out) {
  return [&out](const toml::node& n, const std::string& at) {
    if (!n.is_boolean()) wrong_type(at, "true or false");
    out = *n.value<bool>();
  };
}
Setter real_into(double& out) {
  return [&out](const toml::node& n, const std::string& at) {
    if (!n.is_number()) wrong_type(at, "a number");
    out = *n.value<double>();
  };
}
template <typename Int>
Setter integer_into(Int& out, long long lo, long long hi) {
  return [&out, lo, hi](const toml::node& n, const std::string& at) {
    if (!n.is_integer()) wrong_type(at, "a whole number");
    const long long v = *n.value<long long>();
    if (v < lo || v > hi) throw Error(fmt::format("{} must be in [{}, {}], not {}", at, lo, hi, v));
    out = static_cast<Int>(v);
  };
}
Setter strings_into(std::vector<std::string>& out) {
  return [&out](const toml::node& n, const std::string& at) {
    const toml::array* a = n.as_array();
    if (!a) wrong_type(at, "an array of strings");
    out.clear();
    for (const toml::node& e : *a) {
      const auto v = e.value<std::string>();
      if (!v) wrong_type(at, "an array of strings");
      out.push_back(*v);
    }
  };
}

}  // namespace

DatasetConfig parse_dataset_config(std::string_view text, const std::string& file) {
  DatasetConfig c;
  DatasetOptions& o = c.options;
  std::string root, preset_name;
  Camera intrinsics;
  bool has_intrinsics = false;
  ImageSequenceOptions& seq = o.image_sequence;
  const std::map<std::string, Setter> setters = {
      {"dataset", string_into(c.dataset)},
      {"root", string_into(root)},
      {"split", string_into(o.split)},
      {"subset", string_into(o.subset)},
      {"sequences", strings_into(o.sequences)},
      {"labels_only", bool_into(o.labels_only)},
      {"camera", string_into(preset_name)},
      {"camera_intrinsics.fx_px", real_into(intrinsics.fx_px)},
      {"camera_intrinsics.fy_px", real_into(intrinsics.fy_px)},
      {"camera_intrinsics.cx_px", real_into(intrinsics.cx_px)},
      {"camera_intrinsics.cy_px", real_into(intrinsics.cy_px)},
      {"camera_intrinsics.width_px", integer_into(intrinsics.width_px, 1, 1 << 15)},
      {"camera_intrinsics.height_px", integer_into(intrinsics.height_px, 1, 1 << 15)},
      {"camera_intrinsics.y_up", bool_into(intrinsics.y_up)},
      {"icvl.skip_malformed_lines", bool_into(o.icvl.skip_malformed_lines)},
      {"nyu.kinect", integer_into(o.nyu.kinect, 1, 3)},
      {"nyu.joint_set", string_into(o.nyu.joint_set)},
      {"nyu.joint_source", string_into(o.nyu.joint_source)},
      {"nyu.max_label_disagreement_mm", real_into(o.nyu.max_label_disagreement_mm)},
      {"cvar.fold", integer_into(o.cvar.fold, 0, 1000)},
      {"cvar.fold_count", integer_into(o.cvar.fold_count, 2, 1000)},
      {"dexter1.mirror_x", bool_into(o.dexter1.mirror_x)},
      {"dexter1.background_mm", real_into(o.dexter1.background_mm)},
      {"image_sequence.name", string_into(seq.name)},
      {"image_sequence.depth_pattern", string_into(seq.depth_pattern)},
      {"image_sequence.labels_pattern", string_into(seq.labels_pattern)},
      {"image_sequence.labels_required", bool_into(seq.labels_required)},
      {"image_sequence.depth_scale_mm", real_into(seq.depth_scale_mm)},
      {"image_sequence.max_valid_mm", real_into(seq.max_valid_mm)},
      {"image_sequence.joints_file", string_into(seq.joints_file)},
      {"image_sequence.joint_layout", string_into(seq.joint_layout)},
      {"image_sequence.joints_uvd", bool_into(seq.joints_uvd)},
      {"image_sequence.unmapped_colour_part", integer_into(seq.unmapped_colour_part, 0, 255)},
      {"image_sequence.invalid_raw",
       [&seq](const toml::node& n, const std::string& at) {
         const toml::array* a = n.as_array();
         if (!a) wrong_type(at, "an array of raw values in [0, 65535]");
         seq.invalid_raw.clear();
         for (const toml::node& e : *a) {
           if (!e.is_integer() || *e.value<long long>() < 0 || *e.value<long long>() > 65535)
             wrong_type(at, "an array of raw values in [0, 65535]");
           seq.invalid_raw.push_back(static_cast<std::uint16_t>(*e.value<long long>()));
         }
       }},
      {"image_sequence.label_colours",
       [&seq](const toml::node& n, const std::string& at) {
         const toml::array* a = n.as_array();
         if (!a) wrong_type(at, "an array of [r, g, b, part] entries in [0, 255]");
         seq.label_colours.clear();
         for (const toml::node& e : *a) {
           const toml::array* q = e.as_array();
           if (!q || q->size() != 4) wrong_type(at, "an array of [r, g, b, part] entries in [0, 255]");
           std::array<std::uint8_t, 4> v{};
           for (std::size_t k = 0; k < 4; ++k) {
             const toml::node& x = *q->get(k);
             if (!x.is_integer() || *x.value<long long>() < 0 || *x.value<long long>() > 255)
               wrong_type(at, "an array of [r, g, b, part] entries in [0, 255]");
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
    throw Error(fmt::format("{}:{}: {}", file, e.source().begin.line, e.description()));
  }
  apply_toml_settings(table, file, setters, [&](const std::string& name) {
    if (name == "camera_intrinsics") has_intrinsics = true;
  });
  c.root = root;
  if (!preset_name.empty()) o.camera = camera_preset(preset_name);
  if (has_intrinsics) {
    if (intrinsics.fx_px <= 0 || intrinsics.fy_px <= 0 || intrinsics.width_px <= 0 || intrinsics.height_px <= 0)
      throw Error(fmt::format("{}: [camera_intrinsics] needs positive fx_px, fy_px, width_px and height_px", file));
    intrinsics.name = "custom";
    o.camera = intrinsics;
  }
  return c;
}

DatasetConfig read_dataset_config(const std::filesystem::path& path) {
  return parse_dataset_config(read_text_file(path), path.string());
}

}  // namespace hf
