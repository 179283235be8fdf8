#include "eval/frame_range.hpp"

#include "datasets/core/error.hpp"

#include <charconv>
#include <fmt/format.h>

namespace hf::eval {

namespace {
std::optional<std::size_t> parse_index(std::string_view s) {
  std::size_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}
}  // namespace

std::string FrameRange::to_string() const { return fmt::format("{}:{}", begin, end); }

std::string FrameRangeSpec::to_string() const {
  return end ? fmt::format("{}:{}", begin, *end) : fmt::format("{}:", begin);
}

FrameRangeSpec parse_frame_range(std::string_view text, std::string_view where) {
  const auto colon = text.find(':');
  const auto bad = [&] {
    return core::Error(fmt::format("{}: frame range '{}' is not BEGIN:END (0-based, END exclusive, e.g. 0:702)", where, text));
  };
  if (colon == std::string_view::npos) throw bad();
  const std::string_view a = text.substr(0, colon), b = text.substr(colon + 1);
  FrameRangeSpec spec;
  if (!a.empty()) {
    const auto v = parse_index(a);
    if (!v) throw bad();
    spec.begin = *v;
  }
  if (!b.empty()) {
    spec.end = parse_index(b);
    if (!spec.end) throw bad();
    if (*spec.end <= spec.begin) throw core::Error(fmt::format("{}: frame range '{}' is empty", where, text));
  }
  return spec;
}

FrameRange resolve(const FrameRangeSpec& spec, std::size_t frame_count, std::string_view where) {
  const std::size_t end = spec.end.value_or(frame_count);
  if (end > frame_count || spec.begin >= end)
    throw core::Error(fmt::format("{}: frame range {} does not fit the {} ground-truth frames", where, spec.to_string(),
                            frame_count));
  return {spec.begin, end};
}

}  // namespace hf::eval
