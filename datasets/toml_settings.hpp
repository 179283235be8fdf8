#pragma once
// Applying a TOML file to named settings: every key (sub-tables give dotted names, e.g.
// "forest.max_depth") goes to its setter, and a key without one is an error naming the file, the
// line and the key, so a typo never falls back silently to a default. Header-only: include it only
// in the .cpp files that parse settings (they link toml++).
#include "datasets/error.hpp"

#include <fmt/format.h>
#include <functional>
#include <map>
#include <string>
#include <toml++/toml.h>

namespace hf {

// `at` is "file:line: setting 'name'", for the setter's own errors.
using TomlSetter = std::function<void(const toml::node& value, const std::string& at)>;

inline void apply_toml_settings(const toml::table& table, const std::string& file,
                                const std::map<std::string, TomlSetter>& setters,
                                const std::function<void(const std::string& name)>& on_key = {}) {
  std::function<void(const toml::table&, const std::string&)> walk = [&](const toml::table& t, const std::string& prefix) {
    for (const auto& [key, node] : t) {
      const std::string name = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
      if (on_key) on_key(name);
      if (const toml::table* sub = node.as_table()) {
        walk(*sub, name);
        continue;
      }
      const std::string at = fmt::format("{}:{}: setting '{}'", file, node.source().begin.line, name);
      const auto it = setters.find(name);
      if (it == setters.end()) throw Error(fmt::format("{} is not a known setting", at));
      it->second(node, at);
    }
  };
  walk(table, "");
}

}  // namespace hf
