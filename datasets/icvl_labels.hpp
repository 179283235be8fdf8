#pragma once
// ICVL label files (Tang et al., CVPR 2014): one frame per line,
//   <relative image path> u1 v1 d1 ... u16 v16 d16      (u, v pixels, d mm)
// in the joint order Palm, then root/mid/tip for thumb, index, middle, ring, pinky.
// Training/labels.txt and Testing/test_seq_{1,2}.txt share the format.
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hf::datasets {

inline constexpr int kIcvlJointCount = 16;

struct IcvlLabel {
  std::string image_path;                       // as written, e.g. "test_seq_1/image_0000.png"
  std::size_t line_number = 0;                  // in the label file, for messages
  std::array<double, 3 * kIcvlJointCount> uvd;  // joint j at [3j, 3j+2]
};

struct IcvlLabelFile {
  std::vector<IcvlLabel> labels;
  std::vector<std::size_t> skipped_lines;  // malformed lines left out (only when skipping was asked for)
};

// A line with the wrong number of values is an hf::core::Error naming the file and line, unless
// `skip_malformed` (the full training file has a few such lines): then it is recorded and left out.
IcvlLabelFile parse_icvl_labels(std::string_view text, std::string_view file_name, bool skip_malformed = false);
IcvlLabelFile read_icvl_labels(const std::filesystem::path& path, bool skip_malformed = false);

// The in-plane-rotated augmented copies of the training set live in folders whose name (the first
// path component) has at most 6 characters; the 12 originals are capture timestamps.
bool icvl_is_rotated_copy(std::string_view image_path);

}  // namespace hf::datasets
