#include "datasets/label_text.hpp"

#include "datasets/core/error.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <system_error>
#include <sstream>

namespace hf::datasets {

std::string read_text_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw core::Error(fmt::format("{}: is a folder, not a file", path.string()));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::Error(fmt::format("{}: cannot open ({})", path.string(), std::strerror(errno)));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw core::Error(fmt::format("{}: read failed", path.string()));
  return std::move(buffer).str();
}

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
}  // namespace

std::vector<TextLine> tokenize_lines(std::string_view text, bool comma_separates, bool keep_blank) {
  std::vector<TextLine> lines;
  std::size_t line_number = 0, pos = 0;
  if (text.starts_with("\xEF\xBB\xBF")) pos = 3;  // a UTF-8 byte-order mark is not part of the first field
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++line_number;
    TextLine line{line_number, {}};
    std::size_t i = pos;
    while (i < end) {
      while (i < end && (is_space(text[i]) || (comma_separates && text[i] == ','))) ++i;
      const std::size_t start = i;
      while (i < end && !is_space(text[i]) && !(comma_separates && text[i] == ',')) ++i;
      if (i > start) line.tokens.push_back(text.substr(start, i - start));
    }
    if (!line.tokens.empty() || keep_blank) lines.push_back(std::move(line));
    pos = end + 1;
  }
  return lines;
}

double parse_number(std::string_view token, std::string_view file, std::size_t line, std::string_view field) {
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);  // from_chars rejects a leading '+'
  double value = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(value) || t.empty())
    throw core::Error(fmt::format("{}:{}: {} is not a number ('{}')", file, line, field, token));
  return value;
}

long long parse_integer(std::string_view token, std::string_view file, std::size_t line, std::string_view field) {
  long long value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size() || token.empty())
    throw core::Error(fmt::format("{}:{}: {} is not a whole number ('{}')", file, line, field, token));
  return value;
}

}  // namespace hf::datasets
