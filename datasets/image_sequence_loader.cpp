#include "datasets/image_sequence_loader.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/core/error.hpp"
#include "datasets/image_io.hpp"
#include "datasets/label_text.hpp"
#include "datasets/uvd_joints.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>

namespace hf::datasets {

namespace fs = std::filesystem;

ImageSequenceOptions mshd_preset() { return ImageSequenceOptions{}; }

namespace {

constexpr std::string_view kSeq = "{seq}", kIndex = "{index}";

std::string replace_all(std::string s, std::string_view what, std::string_view with) {
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + with.size())) s.replace(p, what.size(), with);
  return s;
}

std::vector<std::string> split_path(const std::string& pattern) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= pattern.size()) {
    const std::size_t slash = pattern.find('/', start);
    const std::size_t end = slash == std::string::npos ? pattern.size() : slash;
    if (end > start) parts.push_back(pattern.substr(start, end - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return parts;
}

// name = prefix + wildcard + suffix with a non-empty wildcard; returns it, or "" when no match.
std::string match_one(std::string_view name, std::string_view component, std::string_view placeholder) {
  const std::size_t p = component.find(placeholder);
  const std::string_view prefix = component.substr(0, p), suffix = component.substr(p + placeholder.size());
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix)) return {};
  return std::string(name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()));
}

std::vector<std::string> discover_sequences(const fs::path& root, const std::string& pattern) {
  const std::vector<std::string> parts = split_path(pattern);
  fs::path dir = root;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& c = parts[k];
    if (c.find(kSeq) == std::string::npos) {
      dir /= c;
      continue;
    }
    if (c.find(kSeq) != c.rfind(kSeq) || c.find(kIndex) != std::string::npos)
      throw core::Error(fmt::format("depth pattern '{}': component '{}' cannot name the sequences (list them instead)", pattern, c));
    if (!fs::is_directory(dir)) throw core::Error(fmt::format("{}: no such directory (depth pattern '{}')", dir.string(), pattern));
    std::vector<std::string> seqs;
    const bool last = k + 1 == parts.size();
    for (const auto& e : fs::directory_iterator(dir)) {
      if (last ? !e.is_regular_file() : !e.is_directory()) continue;
      const std::string s = match_one(e.path().filename().string(), c, kSeq);
      if (!s.empty()) seqs.push_back(s);
    }
    std::sort(seqs.begin(), seqs.end());
    if (seqs.empty()) throw core::Error(fmt::format("{}: nothing matches '{}' of depth pattern '{}'", dir.string(), c, pattern));
    return seqs;
  }
  return {""};  // no {seq}: one unnamed sequence
}

std::uint8_t part_of(const std::vector<LabelColour>& table, std::uint8_t unmapped, const std::uint8_t* rgb) {
  for (const LabelColour& c : table)
    if (c.r == rgb[0] && c.g == rgb[1] && c.b == rgb[2]) return c.part;
  return unmapped;
}

}  // namespace

ImageSequenceDataset::ImageSequenceDataset(const fs::path& root, ImageSequenceOptions options)
    : root_(root), options_(std::move(options)) {
  if (!fs::is_directory(root_)) throw core::Error(fmt::format("{}: {} root is not a directory", root_.string(), options_.name));
  const std::vector<std::string> parts = split_path(options_.depth_pattern);
  if (parts.empty() || parts.back().find(kIndex) == std::string::npos ||
      parts.back().find(kIndex) != parts.back().rfind(kIndex))
    throw core::Error(fmt::format("depth pattern '{}': its file name must hold {{index}} once", options_.depth_pattern));
  benchmark_joints(options_.joint_layout);  // fails early on an unknown joint set
  encoding_.scale_mm = options_.depth_scale_mm;
  encoding_.invalid_raw = options_.invalid_raw;
  encoding_.max_valid_mm = options_.max_valid_mm;
  encoding_.width_px = options_.camera.width_px;
  encoding_.height_px = options_.camera.height_px;
  sequences_ = options_.sequences.empty() ? discover_sequences(root_, options_.depth_pattern) : options_.sequences;
  const int joint_count = benchmark_joints(options_.joint_layout).layout.size();

  for (std::size_t s = 0; s < sequences_.size(); ++s) {
    const std::string pattern = replace_all(options_.depth_pattern, kSeq, sequences_[s]);
    const fs::path file_pattern = fs::path(pattern).filename();
    const fs::path dir = root_ / fs::path(pattern).parent_path();
    if (!fs::is_directory(dir)) throw core::Error(fmt::format("{}: no such directory (sequence '{}')", dir.string(), sequences_[s]));
    std::vector<std::pair<long long, std::string>> found;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      const std::string idx = match_one(e.path().filename().string(), file_pattern.string(), kIndex);
      if (idx.empty() || !std::all_of(idx.begin(), idx.end(), [](char c) { return c >= '0' && c <= '9'; }) || idx.size() > 18)
        continue;
      found.emplace_back(std::stoll(idx), idx);
    }
    std::sort(found.begin(), found.end());
    if (found.empty()) throw core::Error(fmt::format("{}: no depth image matches '{}'", dir.string(), file_pattern.string()));

    std::vector<std::vector<double>> joints;
    if (!options_.joints_file.empty()) {
      const fs::path jf = root_ / replace_all(options_.joints_file, kSeq, sequences_[s]);
      const std::string text = read_text_file(jf);
      for (const TextLine& line : tokenize_lines(text)) {
        const std::size_t expected = 3 * static_cast<std::size_t>(joint_count);
        const std::size_t skip = line.tokens.size() == expected + 1 ? 1 : 0;
        if (line.tokens.size() != expected + skip)
          throw core::Error(fmt::format("{}:{}: expected {} joint values (optionally after a name), found {} values", jf.string(),
                                  line.line_number, expected, line.tokens.size()));
        std::vector<double> v;
        for (std::size_t k = skip; k < line.tokens.size(); ++k)
          v.push_back(parse_number(line.tokens[k], jf.string(), line.line_number, fmt::format("joint value {}", k - skip)));
        joints.push_back(std::move(v));
      }
      if (joints.size() != found.size())
        throw core::Error(fmt::format("{}: {} joint lines for {} depth images of sequence '{}'", jf.string(), joints.size(),
                                found.size(), sequences_[s]));
    }
    for (std::size_t i = 0; i < found.size(); ++i) {
      Entry e;
      e.sequence = s;
      e.index_text = found[i].second;
      e.depth = root_ / replace_all(pattern, kIndex, e.index_text);
      if (!options_.labels_pattern.empty())
        e.labels = root_ / replace_all(replace_all(options_.labels_pattern, kSeq, sequences_[s]), kIndex, e.index_text);
      if (!joints.empty()) e.joint_values = std::move(joints[i]);
      frames_.push_back(std::move(e));
    }
  }
}

const JointLayout& ImageSequenceDataset::layout() const { return benchmark_joints(options_.joint_layout).layout; }

Frame ImageSequenceDataset::load(std::size_t index) const {
  if (index >= frames_.size())
    throw core::Error(fmt::format("{} frame {} out of range ({} frames)", options_.name, index, frames_.size()));
  const Entry& e = frames_[index];
  Frame f;
  f.sequence = sequences_[e.sequence];
  f.id = f.sequence.empty() ? e.index_text : f.sequence + "/" + e.index_text;
  f.camera = options_.camera;
  f.layout = &layout();
  f.depth = read_depth_png(e.depth, encoding_);
  if (e.joint_values.empty()) f.joints = JointPositions(layout().size());
  else if (options_.joints_uvd) f.joints = joints_from_uvd(e.joint_values, f.camera);
  else {
    f.joints = JointPositions(layout().size());
    for (int j = 0; j < f.joints.size(); ++j)
      f.joints.set(j, Eigen::Vector3d(e.joint_values[3 * j], e.joint_values[3 * j + 1], e.joint_values[3 * j + 2]));
  }
  if (!e.labels.empty() && (options_.labels_required || fs::is_regular_file(e.labels))) {
    const RgbImage8 rgb = read_png_rgb8(e.labels);
    if (rgb.width_px != f.depth.width() || rgb.height_px != f.depth.height())
      throw core::Error(fmt::format("{}: label image is {}x{}, its depth image {}x{}", e.labels.string(), rgb.width_px,
                              rgb.height_px, f.depth.width(), f.depth.height()));
    PartLabelImage parts{rgb.width_px, rgb.height_px, std::vector<std::uint8_t>(static_cast<std::size_t>(rgb.width_px) * rgb.height_px)};
    for (std::size_t i = 0; i < parts.labels.size(); ++i)
      parts.labels[i] = part_of(options_.label_colours, options_.unmapped_colour_part, &rgb.rgb[3 * i]);
    f.parts = std::move(parts);
  }
  return f;
}

}  // namespace hf::datasets
