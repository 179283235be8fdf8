#pragma once
// CLI11 checks shared by every tool's main (issue 14): a stated range for every number, shown in
// --help and checked at parse time, and a one-line failure naming the flag. Header-only: include it
// only in the files that define command-line flags (they link CLI11).
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <string>
#include <type_traits>

namespace hf::core::cli {

// The value lies in [lo, hi] (or (lo, hi] when `lo_open`). Rejects what CLI11 alone lets through:
// a negative number given to an unsigned flag (CLI11 wraps "-1" to 2^64 - 1), NaN and infinities.
template <typename T>
CLI::Validator in_range(T lo, T hi, bool lo_open = false) {
  const std::string text = fmt::format("{}{}, {}]", lo_open ? "(" : "[", lo, hi);
  return CLI::Validator(
      [lo, hi, lo_open, text](std::string& input) -> std::string {
        const std::string bad = fmt::format("value '{}' is not in {}", input, text);
        if constexpr (std::is_unsigned_v<T>)
          if (input.find('-') != std::string::npos) return bad;
        T v{};
        if (!CLI::detail::lexical_cast(input, v)) return bad;
        if constexpr (std::is_floating_point_v<T>)
          if (!std::isfinite(v)) return bad;
        if (v > hi || v < lo || (lo_open && v == lo)) return bad;
        return {};
      },
      "in " + text);
}

// One line "<tool>: error: <flag>: <what is wrong>", so a script's last stderr line names the flag
// (CLI11's default ends with a line that names nothing).
inline std::string one_line_failure(const CLI::App* app, const CLI::Error& e) {
  return fmt::format("{}: error: {} (--help lists the flags and their ranges)\n",
                     std::filesystem::path(app->get_name()).filename().string(), e.what());
}

}  // namespace hf::core::cli
