#include "datasets/cvar_labels.hpp"

#include "datasets/core/error.hpp"
#include "datasets/label_text.hpp"
#include "datasets/physical_limits.hpp"

#include <fmt/format.h>

namespace hf::datasets {

namespace {

// "./CVAR/P1/000000_depth.png" -> "000000_depth.png", checking that the folder is `folder`.
std::string frame_name(std::string_view token, std::string_view file, std::size_t line, std::string_view folder) {
  const std::size_t slash = token.rfind('/');
  if (slash == std::string_view::npos) return std::string(token);
  const std::string_view dir = token.substr(0, slash);
  const std::size_t prev = dir.rfind('/');
  const std::string_view parent = prev == std::string_view::npos ? dir : dir.substr(prev + 1);
  if (!folder.empty() && parent != folder && parent != ".")
    throw core::Error(fmt::format("{}:{}: frame '{}' belongs to folder '{}', not '{}'", file, line, token, parent, folder));
  return std::string(token.substr(slash + 1));
}

// The per-frame lines after the count header, which must agree with the number of lines.
std::vector<TextLine> counted_lines(std::string_view text, std::string_view file) {
  std::vector<TextLine> lines = tokenize_lines(text);
  if (lines.empty()) throw core::Error(fmt::format("{}: empty file (expected a frame-count header line)", file));
  const TextLine& header = lines.front();
  if (header.tokens.size() != 1)
    throw core::Error(fmt::format("{}:{}: expected the frame-count header line, found {} values", file, header.line_number,
                            header.tokens.size()));
  const long long count = parse_integer(header.tokens[0], file, header.line_number, "frame count");
  if (count < 0 || static_cast<std::size_t>(count) != lines.size() - 1)
    throw core::Error(fmt::format("{}:{}: header says {} frames but the file has {} frame lines", file, header.line_number,
                            count, lines.size() - 1));
  lines.erase(lines.begin());
  return lines;
}

int joint_index(std::string_view token, std::string_view file, std::size_t line) {
  const long long j = parse_integer(token, file, line, "joint index");
  if (j < 0 || j >= kCvarJointCount)
    throw core::Error(fmt::format("{}:{}: joint index {} is outside 0..{}", file, line, j, kCvarJointCount - 1));
  return static_cast<int>(j);
}

}  // namespace

std::vector<CvarJointLabel> parse_cvar_joints(std::string_view text, std::string_view file, std::string_view folder) {
  std::vector<CvarJointLabel> out;
  for (const TextLine& line : counted_lines(text, file)) {
    constexpr std::size_t expected = 1 + 3 * kCvarJointCount;
    if (line.tokens.size() != expected)
      throw core::Error(fmt::format("{}:{}: expected an image path and {} values, found {} values", file, line.line_number,
                              expected - 1, line.tokens.size() - 1));
    CvarJointLabel label;
    label.image_name = frame_name(line.tokens[0], file, line.line_number, folder);
    label.line_number = line.line_number;
    for (std::size_t k = 0; k + 1 < expected; ++k)
      label.uvd[k] = parse_number(line.tokens[k + 1], file, line.line_number, fmt::format("joint {} {}", k / 3, "uvz"[k % 3]));
    // A z <= 0 marks a missing joint; anything else must be a place a sensor could see.
    for (int j = 0; j < kCvarJointCount; ++j)
      check_joint_uvd({label.uvd[3 * j], label.uvd[3 * j + 1], label.uvd[3 * j + 2]},
                      fmt::format("{}:{}: frame {}", file, line.line_number, label.image_name), fmt::format("joint {}", j));
    out.push_back(std::move(label));
  }
  return out;
}

std::vector<std::pair<std::string, std::vector<int>>> parse_cvar_visibility(std::string_view text, std::string_view file,
                                                                            std::string_view folder) {
  std::vector<std::pair<std::string, std::vector<int>>> out;
  for (const TextLine& line : counted_lines(text, file)) {
    if (line.tokens.size() == 1) continue;
    std::vector<int> joints;
    for (std::size_t k = 1; k < line.tokens.size(); ++k) joints.push_back(joint_index(line.tokens[k], file, line.line_number));
    out.emplace_back(frame_name(line.tokens[0], file, line.line_number, folder), std::move(joints));
  }
  return out;
}

std::vector<std::pair<std::string, std::vector<CvarZOrder>>> parse_cvar_zorder(std::string_view text, std::string_view file,
                                                                               std::string_view folder) {
  std::vector<std::pair<std::string, std::vector<CvarZOrder>>> out;
  for (const TextLine& line : counted_lines(text, file)) {
    if (line.tokens.size() == 1) continue;
    if ((line.tokens.size() - 1) % 4 != 0)
      throw core::Error(fmt::format("{}:{}: {} values do not form z-order 4-tuples", file, line.line_number, line.tokens.size() - 1));
    std::vector<CvarZOrder> tuples;
    for (std::size_t k = 1; k < line.tokens.size(); k += 4) {
      CvarZOrder z{joint_index(line.tokens[k], file, line.line_number), joint_index(line.tokens[k + 1], file, line.line_number),
                   joint_index(line.tokens[k + 2], file, line.line_number), joint_index(line.tokens[k + 3], file, line.line_number)};
      const bool same_pair = (z.closer == z.joint_a && z.farther == z.joint_b) || (z.closer == z.joint_b && z.farther == z.joint_a);
      if (!same_pair)
        throw core::Error(fmt::format("{}:{}: z-order tuple ({}, {}, {}, {}) does not reorder its own pair", file, line.line_number,
                                z.joint_a, z.joint_b, z.closer, z.farther));
      tuples.push_back(z);
    }
    out.emplace_back(frame_name(line.tokens[0], file, line.line_number, folder), std::move(tuples));
  }
  return out;
}

std::vector<std::string> parse_cvar_subset(std::string_view text, std::string_view file, std::string_view folder) {
  std::vector<std::string> out;
  for (const TextLine& line : tokenize_lines(text)) {
    if (line.tokens.size() != 1)
      throw core::Error(fmt::format("{}:{}: expected one frame name, found {} values", file, line.line_number, line.tokens.size()));
    out.push_back(frame_name(line.tokens[0], file, line.line_number, folder));
  }
  return out;
}

std::vector<CvarFingertipVisibility> parse_cvar_fingertip_visibility(std::string_view text, std::string_view file,
                                                                    std::string_view folder) {
  std::vector<CvarFingertipVisibility> out;
  for (const TextLine& line : tokenize_lines(text)) {
    if (line.tokens.size() != 6)
      throw core::Error(fmt::format("{}:{}: expected a frame name and 5 visibility flags, found {} values", file, line.line_number,
                              line.tokens.size() - 1));
    CvarFingertipVisibility v;
    for (int k = 0; k < 5; ++k) {
      const long long f = parse_integer(line.tokens[k + 1], file, line.line_number, fmt::format("fingertip {} flag", k));
      if (f != 0 && f != 1) throw core::Error(fmt::format("{}:{}: fingertip {} flag is {}, not 0 or 1", file, line.line_number, k, f));
      v.visible[k] = static_cast<std::uint8_t>(f);
    }
    v.image_name = frame_name(line.tokens[0], file, line.line_number, folder);
    v.line_number = line.line_number;
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace hf::datasets
