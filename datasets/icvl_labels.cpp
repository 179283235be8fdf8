#include "datasets/icvl_labels.hpp"

#include "datasets/core/error.hpp"
#include "datasets/label_text.hpp"

#include <fmt/format.h>

namespace hf::datasets {

IcvlLabelFile parse_icvl_labels(std::string_view text, std::string_view file_name, bool skip_malformed) {
  IcvlLabelFile out;
  for (const TextLine& line : tokenize_lines(text)) {
    constexpr std::size_t expected = 1 + 3 * kIcvlJointCount;
    if (line.tokens.size() != expected) {
      if (skip_malformed) {
        out.skipped_lines.push_back(line.line_number);
        continue;
      }
      throw core::Error(fmt::format("{}:{}: expected an image path and {} values, found {} values", file_name,
                              line.line_number, expected - 1, line.tokens.size() - 1));
    }
    IcvlLabel label;
    label.image_path = std::string(line.tokens[0]);
    label.line_number = line.line_number;
    for (std::size_t k = 0; k + 1 < expected; ++k)
      label.uvd[k] = parse_number(line.tokens[k + 1], file_name, line.line_number,
                                  fmt::format("joint {} {}", k / 3, "uvd"[k % 3]));
    out.labels.push_back(std::move(label));
  }
  return out;
}

IcvlLabelFile read_icvl_labels(const std::filesystem::path& path, bool skip_malformed) {
  return parse_icvl_labels(read_text_file(path), path.string(), skip_malformed);
}

bool icvl_is_rotated_copy(std::string_view image_path) {
  const std::size_t slash = image_path.find('/');
  const std::size_t first = slash == std::string_view::npos ? image_path.size() : slash;
  return first <= 6;
}

}  // namespace hf::datasets
