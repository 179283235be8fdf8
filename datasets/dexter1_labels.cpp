#include "datasets/dexter1_labels.hpp"

#include "datasets/core/error.hpp"
#include "datasets/label_text.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace hf::datasets {

std::size_t Dexter1Markers::missing_count() const {
  std::size_t n = 0;
  for (const auto& v : valid) n += static_cast<std::size_t>(std::count(v.begin(), v.end(), std::uint8_t{0}));
  return n;
}

Dexter1Markers parse_dexter1_markers(std::string_view text, std::string_view file, int values_per_marker) {
  if (values_per_marker != 2 && values_per_marker != 3)
    throw core::Error(fmt::format("{}: markers have 2 or 3 values, not {}", file, values_per_marker));
  const std::vector<TextLine> lines = tokenize_lines(text, /*comma_separates=*/true, /*keep_blank=*/true);
  const bool has_blank = std::any_of(lines.begin(), lines.end(), [](const TextLine& l) { return l.tokens.empty(); });

  // Group the non-blank lines into frames.
  std::vector<std::vector<const TextLine*>> blocks;
  std::vector<const TextLine*> current;
  auto close_block = [&]() {
    if (current.empty()) return;
    if (current.size() != kDexter1MarkerCount)
      throw core::Error(fmt::format("{}:{}: frame {} has {} marker lines, expected {}", file, current.front()->line_number,
                              blocks.size(), current.size(), kDexter1MarkerCount));
    blocks.push_back(std::move(current));
    current.clear();
  };
  for (const TextLine& line : lines) {
    if (line.tokens.empty()) {
      close_block();
      continue;
    }
    current.push_back(&line);
    if (!has_blank && current.size() == kDexter1MarkerCount) close_block();
  }
  close_block();

  Dexter1Markers out;
  out.values_per_marker = values_per_marker;
  out.values.reserve(blocks.size());
  out.valid.reserve(blocks.size());
  for (const auto& block : blocks) {
    std::array<double, 18> values{};
    std::array<std::uint8_t, 6> valid{};
    for (int m = 0; m < kDexter1MarkerCount; ++m) {
      const TextLine& line = *block[m];
      if (static_cast<int>(line.tokens.size()) != values_per_marker)
        throw core::Error(fmt::format("{}:{}: expected {} values, found {}", file, line.line_number, values_per_marker,
                                line.tokens.size()));
      bool missing = false;
      for (int k = 0; k < values_per_marker; ++k) {
        const double v = parse_number(line.tokens[k], file, line.line_number, fmt::format("marker {} value {}", m, k));
        missing = missing || std::abs(v) >= kDexter1MissingThreshold;
        values[values_per_marker * m + k] = v;
      }
      valid[m] = missing ? 0 : 1;
      if (missing)
        for (int k = 0; k < values_per_marker; ++k) values[values_per_marker * m + k] = 0.0;
    }
    out.values.push_back(values);
    out.valid.push_back(valid);
  }
  return out;
}

Dexter1Markers read_dexter1_markers(const std::filesystem::path& path, int values_per_marker) {
  return parse_dexter1_markers(read_text_file(path), path.string(), values_per_marker);
}

}  // namespace hf::datasets
