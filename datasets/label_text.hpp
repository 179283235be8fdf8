#pragma once
// Tokenising the benchmarks' text label files. The files in the wild end lines with LF, CRLF or
// CR CR LF (ICVL's test files) and some end every line with a trailing space, so a line ends at
// '\n' only and '\r' counts as whitespace. Every number is parsed with its file, line and field
// named, so a bad value gives a one-line hf::core::Error that points at it.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hf::datasets {

// Whole file as bytes; throws hf::core::Error "<path>: cannot open (...)" when it is missing or unreadable.
std::string read_text_file(const std::filesystem::path& path);

struct TextLine {
  std::size_t line_number = 0;  // 1-based, as an editor shows it
  std::vector<std::string_view> tokens;
};

// Lines of `text` split into tokens on whitespace (and on commas when `comma_separates`, as in
// Dexter1's "x, y, z"). Blank lines are dropped unless `keep_blank` (then they have no tokens).
std::vector<TextLine> tokenize_lines(std::string_view text, bool comma_separates = false, bool keep_blank = false);

// A finite number; throws "<file>:<line>: <field> is not a number ('<token>')".
double parse_number(std::string_view token, std::string_view file, std::size_t line, std::string_view field);
// A whole number; throws likewise.
long long parse_integer(std::string_view token, std::string_view file, std::size_t line, std::string_view field);

}  // namespace hf::datasets
