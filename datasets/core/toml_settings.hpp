#pragma once
// Applying a TOML file to named settings: every key (sub-tables give dotted names, e.g.
// "forest.max_depth") goes to its setter, and a key without one is an error naming the file, the
// line and the key, so a typo never falls back silently to a default. Header-only: include it only
// in the .cpp files that parse settings (they link toml++).
#include "datasets/core/error.hpp"

#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <string_view>
#include <limits>
#include <map>
#include <string>
#include <toml++/toml.h>
#include <vector>

namespace hf::core {

// Parses a TOML file; a syntax error (or a file that cannot be opened) is one error naming the file
// and the line, "file:line: description".
inline toml::table parse_toml_file(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}: {}", path, e.source().begin.line, e.description()));
  }
}

// The same for TOML text (a built-in configuration); `source_name` stands for the file in errors.
inline toml::table parse_toml_text(std::string_view text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}:{}: {}", source_name, e.source().begin.line, e.description()));
  }
}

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

// Typed setters for apply_toml_settings: each checks its node's TOML type and reports
// "<file>:<line>: setting '<name>' must be <what>".
namespace toml_into {

[[noreturn]] inline void wrong_type(const std::string& at, const char* expected) {
  throw Error(fmt::format("{} must be {}", at, expected));
}
inline TomlSetter string(std::string& out) {
  return [&out](const toml::node& n, const std::string& at) {
    const auto v = n.value<std::string>();
    if (!v) wrong_type(at, "a string");
    out = *v;
  };
}
inline TomlSetter boolean(bool& out) {
  return [&out](const toml::node& n, const std::string& at) {
    if (!n.is_boolean()) wrong_type(at, "true or false");
    out = *n.value<bool>();
  };
}
// A finite number in [lo, hi] (or (lo, hi] when `lo_open`): TOML's nan and inf never pass.
inline TomlSetter real(double& out, double lo, double hi, bool lo_open = false) {
  return [&out, lo, hi, lo_open](const toml::node& n, const std::string& at) {
    if (!n.is_number()) wrong_type(at, "a number");
    const double v = *n.value<double>();
    if (!std::isfinite(v) || v > hi || v < lo || (lo_open && v == lo))
      throw Error(fmt::format("{} must be in {}{}, {}], not {}", at, lo_open ? "(" : "[", lo, hi, v));
    out = v;
  };
}
// Any finite number (range checks that mean something are the settings' own).
inline TomlSetter real(double& out) {
  return real(out, -std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
}
template <typename Int>
TomlSetter integer(Int& out, long long lo, long long hi) {
  return [&out, lo, hi](const toml::node& n, const std::string& at) {
    if (!n.is_integer()) wrong_type(at, "a whole number");
    const long long v = *n.value<long long>();
    if (v < lo || v > hi) throw Error(fmt::format("{} must be in [{}, {}], not {}", at, lo, hi, v));
    out = static_cast<Int>(v);
  };
}
// Any whole number the target type holds (range checks that mean something are the settings' own).
template <typename Int>
TomlSetter integer(Int& out) {
  constexpr long long lo = std::numeric_limits<Int>::is_signed ? static_cast<long long>(std::numeric_limits<Int>::min()) : 0;
  constexpr long long hi = std::numeric_limits<Int>::max() > static_cast<unsigned long long>(std::numeric_limits<long long>::max())
                               ? std::numeric_limits<long long>::max()
                               : static_cast<long long>(std::numeric_limits<Int>::max());
  return integer(out, lo, hi);
}
inline TomlSetter strings(std::vector<std::string>& out) {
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

}  // namespace toml_into

}  // namespace hf::core
