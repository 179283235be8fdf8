#include "datasets/community_format.hpp"

#include "datasets/core/atomic_write.hpp"
#include "datasets/core/error.hpp"
#include "datasets/label_text.hpp"
#include "datasets/physical_limits.hpp"

#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <string_view>

namespace hf::datasets {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Splits one line into whitespace-separated tokens without allocating per token.
void tokenize(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
}

bool parse_number(std::string_view tok, double& value) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  return ec == std::errc() && ptr == tok.data() + tok.size();
}
}  // namespace

TextJointFormat text_joint_format(const std::string& name) {
  if (name == "uvd") return TextJointFormat::kUvd;
  if (name == "xyz") return TextJointFormat::kXyz;
  throw core::Error(fmt::format("joint format '{}': expected uvd (u px, v px, d mm) or xyz (mm)", name));
}

UvdTable read_uvd_file(const std::filesystem::path& path, int joint_count, TextJointFormat format) {
  const bool xyz = format == TextJointFormat::kXyz;
  const std::string text = read_text_file(path);  // a folder or an unreadable file is one clear line
  UvdTable table;
  table.source = path.string();
  table.joint_count = joint_count;
  const std::size_t values = 3 * static_cast<std::size_t>(joint_count);
  std::vector<std::string_view> tokens;
  std::optional<std::size_t> header_count;
  int line_no = 0;
  bool first_content_line = true;
  // A UTF-8 byte-order mark (some editors save one) is not part of the first field.
  std::size_t pos = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    const std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    tokenize(line, tokens);
    if (tokens.empty()) continue;
    double v = 0;
    if (first_content_line && tokens.size() == 1) {
      std::size_t n = 0;
      const auto [ptr, ec] = std::from_chars(tokens[0].data(), tokens[0].data() + tokens[0].size(), n);
      if (ec == std::errc() && ptr == tokens[0].data() + tokens[0].size()) {
        header_count = n;
        first_content_line = false;
        continue;
      }
    }
    first_content_line = false;
    std::size_t first = 0;
    std::string name;
    if (!parse_number(tokens[0], v)) {  // a leading image name
      name = std::string(tokens[0]);
      first = 1;
    }
    if (tokens.size() - first != values)
      throw core::Error(fmt::format("{}:{}: expected {} values ({} joints x {}){}, found {}", path.string(), line_no,
                              values, joint_count, xyz ? "x, y, z" : "u, v, d", first ? " after the image name" : "", tokens.size() - first));
    for (std::size_t t = first; t < tokens.size(); ++t) {
      if (!parse_number(tokens[t], v))
        throw core::Error(fmt::format("{}:{}: value {} '{}' is not a number", path.string(), line_no, t - first + 1,
                                tokens[t]));
      table.uvd.push_back(v);
    }
    const double* uvd = table.uvd.data() + table.uvd.size() - values;
    for (int j = 0; j < joint_count; ++j) {
      const Eigen::Vector3d p(uvd[3 * j], uvd[3 * j + 1], uvd[3 * j + 2]);
      if (!p.allFinite()) continue;
      if (xyz)
        check_joint_xyz(p, fmt::format("{}:{}", path.string(), line_no), fmt::format("joint {}", j));
      else
        check_joint_uvd(p, fmt::format("{}:{}", path.string(), line_no), fmt::format("joint {}", j));
    }
    table.frame_names.push_back(std::move(name));
    table.source_lines.push_back(line_no);
  }
  if (header_count && *header_count != table.size())
    throw core::Error(fmt::format("{}:1: header says {} frames but the file holds {}", path.string(), *header_count,
                            table.size()));
  if (table.size() == 0) throw core::Error(fmt::format("{}: no frames", path.string()));
  return table;
}

void write_uvd_file(const std::filesystem::path& path, const UvdTable& table) {
  std::string out;
  out.reserve(table.uvd.size() * 10);
  for (std::size_t f = 0; f < table.size(); ++f) {
    if (!table.frame_names[f].empty()) out += table.frame_names[f];
    const double* p = table.frame(f);
    for (int k = 0; k < 3 * table.joint_count; ++k) {
      if (!out.empty() && out.back() != '\n') out += ' ';
      out += fmt::format("{}", p[k]);
    }
    out += '\n';
  }
  core::write_file_atomically(path, out);
}

std::string sequence_of_frame_name(const std::string& frame_name, const std::string& fallback) {
  const std::string parent = std::filesystem::path(frame_name).parent_path().filename().string();
  return parent.empty() || parent == "." ? fallback : parent;
}

PoseSet pose_set_from_uvd(const UvdTable& table, const Camera& camera, const std::string& joint_set,
                          const std::string& fallback_sequence, bool depth_must_be_positive) {
  PoseSet out;
  out.joint_set = joint_set;
  out.resize(table.size(), table.joint_count);
  for (std::size_t f = 0; f < table.size(); ++f) {
    const double* uvd = table.frame(f);
    for (int j = 0; j < table.joint_count; ++j) {
      const Eigen::Vector3d p(uvd[3 * j], uvd[3 * j + 1], uvd[3 * j + 2]);
      if (!p.allFinite()) continue;
      if (p.z() <= 0) {
        if (depth_must_be_positive) continue;
        throw core::Error(fmt::format("{}:{}: joint {} d is {} mm; a predicted depth must be in (0, {}] mm (nan for no prediction)",
                                      table.source, f < table.source_lines.size() ? table.source_lines[f] : 0, j, p.z(), kMaxDepthMm));
      }
      Eigen::Map<Eigen::Vector3d>(out.xyz_mm.data() + (f * table.joint_count + j) * 3) = camera.uvd_to_xyz(p);
      out.valid[f * table.joint_count + j] = 1;
    }
    out.frame_ids[f] = table.frame_names[f];
    out.sequences[f] = sequence_of_frame_name(table.frame_names[f], fallback_sequence);
  }
  return out;
}

PoseSet pose_set_from_xyz(const UvdTable& table, const std::string& joint_set, const std::string& fallback_sequence) {
  PoseSet out;
  out.joint_set = joint_set;
  out.resize(table.size(), table.joint_count);
  for (std::size_t f = 0; f < table.size(); ++f) {
    const double* xyz = table.frame(f);
    for (int j = 0; j < table.joint_count; ++j) {
      const Eigen::Vector3d p(xyz[3 * j], xyz[3 * j + 1], xyz[3 * j + 2]);
      if (!p.allFinite()) continue;
      if (p.z() <= 0)
        throw core::Error(fmt::format("{}:{}: joint {} z is {} mm; a predicted joint must lie in front of the camera (nan for no prediction)",
                                      table.source, f < table.source_lines.size() ? table.source_lines[f] : 0, j, p.z()));
      Eigen::Map<Eigen::Vector3d>(out.xyz_mm.data() + (f * table.joint_count + j) * 3) = p;
      out.valid[f * table.joint_count + j] = 1;
    }
    out.frame_ids[f] = table.frame_names[f];
    out.sequences[f] = sequence_of_frame_name(table.frame_names[f], fallback_sequence);
  }
  return out;
}

double fraction_outside_image(const UvdTable& table, const Camera& camera) {
  std::size_t finite = 0, outside = 0;
  for (std::size_t k = 0; k + 2 < table.uvd.size(); k += 3) {
    const double u = table.uvd[k], v = table.uvd[k + 1], d = table.uvd[k + 2];
    if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(d)) continue;
    ++finite;
    outside += !(u >= 0 && v >= 0 && u < camera.width_px && v < camera.height_px);
  }
  return finite ? static_cast<double>(outside) / static_cast<double>(finite) : 0.0;
}

}  // namespace hf::datasets
