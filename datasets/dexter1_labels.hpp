#pragma once
// Dexter 1 marker files (Sridhar et al., ICCV 2013): per frame six lines, thumb, index, middle, ring,
// pinky fingertip and palm centre, each "x, y, z" (Pos3D.txt, mm, ToF camera frame) or "u, v"
// (Pos2D.txt, pixels); frames are separated by a blank line (the comma may or may not be followed by
// a space). A marker the annotators could not place is written 3.2001e+007 in every coordinate: it
// becomes an invalid marker here, never a huge number.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace hf::datasets {

inline constexpr int kDexter1MarkerCount = 6;
// Any coordinate at or beyond this magnitude is the missing-marker sentinel (3.2001e7).
inline constexpr double kDexter1MissingThreshold = 1.0e7;

struct Dexter1Markers {
  int values_per_marker = 3;                          // 3 for Pos3D, 2 for Pos2D
  std::vector<std::array<double, 18>> values;         // per frame, marker m at [vpm*m, vpm*m + vpm)
  std::vector<std::array<std::uint8_t, 6>> valid;     // per frame and marker
  std::size_t frame_count() const { return values.size(); }
  std::size_t missing_count() const;
};

// Frames are blocks of six non-blank lines separated by blank lines; a file without any blank line is
// read as consecutive groups of six. A block of another size or a line with the wrong number of
// values is an hf::core::Error naming the file and line.
Dexter1Markers parse_dexter1_markers(std::string_view text, std::string_view file_name, int values_per_marker);
Dexter1Markers read_dexter1_markers(const std::filesystem::path& path, int values_per_marker);

}  // namespace hf::datasets
