#include "eval/eval_config.hpp"

#include "datasets/error.hpp"

#include <fmt/format.h>
#include <set>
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
  j["html"] = html;
  return j;
}

namespace {
struct Reader {
  std::string file;
  fs::path base;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(fmt::format("{}: key '{}': {}", file, key, what));
  }
  void check_keys(const toml::table& t, const std::set<std::string>& known, const std::string& where) const {
    for (const auto& [k, v] : t)
      if (!known.count(std::string(k.str())))
        fail(where.empty() ? std::string(k.str()) : where + "." + std::string(k.str()), "unknown key");
  }
  std::string string(const toml::node& n, const std::string& key) const {
    if (auto s = n.value<std::string>()) return *s;
    fail(key, "expected a string");
  }
  double number(const toml::node& n, const std::string& key) const {
    if (auto d = n.value<double>()) return *d;
    fail(key, "expected a number");
  }
  bool boolean(const toml::node& n, const std::string& key) const {
    if (auto b = n.value<bool>()) return *b;
    fail(key, "expected true or false");
  }
  fs::path path(const toml::node& n, const std::string& key) const {
    const fs::path p = string(n, key);
    return p.is_absolute() ? p : base / p;
  }
  std::vector<std::string> strings(const toml::node& n, const std::string& key) const {
    std::vector<std::string> out;
    if (n.is_string()) return {string(n, key)};
    const toml::array* a = n.as_array();
    if (!a) fail(key, "expected a string or a list of strings");
    for (std::size_t i = 0; i < a->size(); ++i) out.push_back(string(*a->get(i), fmt::format("{}[{}]", key, i)));
    return out;
  }
};
}  // namespace

EvalConfig read_eval_config(const fs::path& path) {
  toml::table t;
  try {
    t = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}: {}", path.string(), e.source().begin.line, e.description()));
  }
  const Reader r{path.string(), path.parent_path()};
  r.check_keys(t,
               {"dataset", "gt", "split", "method", "out", "frames", "thresholds", "joints", "fingertip_radius_mm",
                "visibility", "plots", "html"},
               "");
  EvalConfig c;
  if (auto n = t.get("dataset")) c.dataset = r.string(*n, "dataset");
  if (auto n = t.get("gt"))
    for (const std::string& s : r.strings(*n, "gt")) c.gt.push_back(fs::path(s).is_absolute() ? fs::path(s) : r.base / s);
  if (auto n = t.get("split")) c.split = r.string(*n, "split");
  if (auto n = t.get("out")) c.out = r.path(*n, "out");
  if (auto n = t.get("frames")) c.frames = parse_frame_range(r.string(*n, "frames"), path.string() + ": key 'frames'");
  if (auto n = t.get("joints")) c.joints = r.strings(*n, "joints");
  if (auto n = t.get("fingertip_radius_mm")) c.fingertip_radius_mm = r.number(*n, "fingertip_radius_mm");
  if (auto n = t.get("visibility"))
    for (const std::string& s : r.strings(*n, "visibility"))
      c.visibility.push_back(fs::path(s).is_absolute() ? fs::path(s) : r.base / s);
  if (auto n = t.get("plots")) c.plots = r.boolean(*n, "plots");
  if (auto n = t.get("html")) c.html = r.boolean(*n, "html");
  if (auto n = t.get("thresholds")) {
    const toml::table* th = n->as_table();
    if (!th) r.fail("thresholds", "expected a table with min_mm, max_mm, step_mm");
    r.check_keys(*th, {"min_mm", "max_mm", "step_mm"}, "thresholds");
    if (auto v = th->get("min_mm")) c.thresholds.min_mm = r.number(*v, "thresholds.min_mm");
    if (auto v = th->get("max_mm")) c.thresholds.max_mm = r.number(*v, "thresholds.max_mm");
    if (auto v = th->get("step_mm")) c.thresholds.step_mm = r.number(*v, "thresholds.step_mm");
  }
  if (auto n = t.get("method")) {
    const toml::array* a = n->as_array();
    if (!a) r.fail("method", "expected [[method]] tables");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string key = fmt::format("method[{}]", i);
      const toml::table* m = a->get(i)->as_table();
      if (!m) r.fail(key, "expected a table with name and file");
      r.check_keys(*m, {"name", "file", "frames", "joint_set"}, key);
      MethodSpec spec;
      const toml::node* name = m->get("name");
      const toml::node* file = m->get("file");
      if (!name || !file) r.fail(key, "needs both 'name' and 'file'");
      spec.name = r.string(*name, key + ".name");
      spec.file = r.path(*file, key + ".file");
      if (auto v = m->get("frames"))
        spec.frames = parse_frame_range(r.string(*v, key + ".frames"), path.string() + ": key '" + key + ".frames'");
      if (auto v = m->get("joint_set")) spec.joint_set = r.string(*v, key + ".joint_set");
      c.methods.push_back(spec);
    }
  }
  return c;
}

}  // namespace hf::eval
