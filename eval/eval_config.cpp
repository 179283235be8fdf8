#include "eval/eval_config.hpp"

#include "datasets/community_format.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/toml_settings.hpp"

#include <fmt/format.h>
#include <map>
#include <toml++/toml.h>

namespace hf::eval {

namespace fs = std::filesystem;

nlohmann::json EvalConfig::to_json() const {
  nlohmann::json j;
  j["dataset"] = dataset;
  j["gt"] = nlohmann::json::array();
  for (const auto& p : gt) j["gt"].push_back(p.string());
  j["split"] = split;
  j["method"] = nlohmann::json::array();
  for (const MethodSpec& m : methods) {
    nlohmann::json mj = {{"name", m.name}, {"file", m.file.string()}};
    if (m.frames) mj["frames"] = m.frames->to_string();
    if (!m.joint_set.empty()) mj["joint_set"] = m.joint_set;
    if (!m.text_format.empty()) mj["format"] = m.text_format;
    j["method"].push_back(mj);
  }
  j["out"] = out.string();
  if (frames) j["frames"] = frames->to_string();
  j["thresholds"] = {{"min_mm", thresholds.min_mm}, {"max_mm", thresholds.max_mm}, {"step_mm", thresholds.step_mm}};
  j["joints"] = joints;
  j["fingertip_radius_mm"] = fingertip_radius_mm;
  j["visibility"] = nlohmann::json::array();
  for (const auto& p : visibility) j["visibility"].push_back(p.string());
  j["plots"] = plots;
  j["worst_frames"] = worst_frames;
  j["html"] = html;
  return j;
}

namespace {
// A path from the file's folder when relative.
fs::path from_base(const fs::path& base, const std::string& p) {
  return fs::path(p).is_absolute() ? fs::path(p) : base / p;
}
// A string or an array of strings (gt, visibility and joints take either).
core::TomlSetter string_or_strings(std::vector<std::string>& out) {
  return [&out](const toml::node& n, const std::string& at) {
    if (const auto v = n.value<std::string>()) {
      out = {*v};
      return;
    }
    core::toml_into::strings(out)(n, at);
  };
}
}  // namespace

EvalConfig read_eval_config(const fs::path& path) {
  const toml::table t = core::parse_toml_file(path.string());
  const std::string file = path.string();
  const fs::path base = path.parent_path();
  EvalConfig c;
  std::string out, frames;
  bool has_out = false, has_frames = false;
  std::vector<std::string> gt, visibility;
  using namespace core::toml_into;
  const std::map<std::string, core::TomlSetter> setters = {
      {"dataset", string(c.dataset)},
      {"gt", string_or_strings(gt)},
      {"split", string(c.split)},
      {"out", [&](const toml::node& n, const std::string& at) { string(out)(n, at); has_out = true; }},
      {"frames", [&](const toml::node& n, const std::string& at) { string(frames)(n, at); has_frames = true; }},
      {"joints", string_or_strings(c.joints)},
      {"fingertip_radius_mm", real(c.fingertip_radius_mm, 0, kMaxFingertipRadiusMm, true)},
      {"visibility", string_or_strings(visibility)},
      {"plots", boolean(c.plots)},
      {"worst_frames", integer(c.worst_frames, 0, kMaxWorstFrames)},
      {"html", boolean(c.html)},
      {"thresholds.min_mm", real(c.thresholds.min_mm, 0, kMaxThresholdMm)},
      {"thresholds.max_mm", real(c.thresholds.max_mm, 0, kMaxThresholdMm)},
      {"thresholds.step_mm", real(c.thresholds.step_mm, 0, kMaxThresholdMm, true)},
      {"method",
       [&](const toml::node& n, const std::string& at) {
         const toml::array* a = n.as_array();
         if (!a) throw core::Error(fmt::format("{} must be [[method]] tables", at));
         for (std::size_t i = 0; i < a->size(); ++i) {
           const toml::table* m = a->get(i)->as_table();
           const std::string where = fmt::format("{}:{}: method[{}]", file, a->get(i)->source().begin.line, i);
           if (!m) throw core::Error(fmt::format("{} must be a table with name and file", where));
           MethodSpec spec;
           std::string method_file, method_frames;
           bool has_name = false, has_file = false;
           const std::map<std::string, core::TomlSetter> fields = {
               {"name", [&](const toml::node& v, const std::string& at2) { string(spec.name)(v, at2); has_name = true; }},
               {"file", [&](const toml::node& v, const std::string& at2) { string(method_file)(v, at2); has_file = true; }},
               {"frames", string(method_frames)},
               {"joint_set", string(spec.joint_set)},
               {"format", [&](const toml::node& v, const std::string& at2) {
                  string(spec.text_format)(v, at2);
                  try {
                    datasets::text_joint_format(spec.text_format);
                  } catch (const core::Error& e) {
                    throw core::Error(fmt::format("{}: {}", at2, e.what()));
                  }
                }},
           };
           core::apply_toml_settings(*m, file, fields);
           if (!has_name || !has_file) throw core::Error(fmt::format("{} needs both 'name' and 'file'", where));
           spec.file = from_base(base, method_file);
           if (!method_frames.empty()) spec.frames = parse_frame_range(method_frames, where + ".frames");
           c.methods.push_back(spec);
         }
       }},
  };
  core::apply_toml_settings(t, file, setters);
  for (const std::string& g : gt) c.gt.push_back(from_base(base, g));
  for (const std::string& v : visibility) c.visibility.push_back(from_base(base, v));
  if (has_out) c.out = from_base(base, out);
  if (has_frames) c.frames = parse_frame_range(frames, file + ": setting 'frames'");
  return c;
}

}  // namespace hf::eval
