#pragma once
// CVAR annotation files (Oberweger et al., CVPR 2016), one folder Pk per sequence:
//   joint.txt        header line "<frame count>", then per frame: ./CVAR/Pk/NNNNNN_depth.png and
//                    21 x (u px, v px, z mm) in MSRA order
//   vis.txt          header, then per frame: name and the indices of the visible joints (reference
//                    frames only; other lines hold the name alone)
//   pb.txt           header, then per frame: name and z-order 4-tuples (a, b, c, d): joints a, b with
//                    c closer to the camera than d
//   subset_files.txt no header; the names of the reference frames
//   visible_fingertips.txt (AR-glasses evaluation, when present): no header; a bare file name and
//                    5 flags (1 = visible), fingertips ordered pinky -> thumb as clicked
// Names are reduced to the file name ("000000_depth.png"); the folder in the "./CVAR/Pk/" prefix must
// be the folder the file sits in.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hf::datasets {

inline constexpr int kCvarJointCount = 21;

struct CvarJointLabel {
  std::string image_name;  // "000000_depth.png"
  std::size_t line_number = 0;
  std::array<double, 3 * kCvarJointCount> uvd;
};

struct CvarZOrder {
  int joint_a = 0, joint_b = 0, closer = 0, farther = 0;
};

struct CvarFingertipVisibility {
  std::string image_name;  // "000000_depth.png"
  std::size_t line_number = 0;
  std::array<std::uint8_t, 5> visible{};  // 1 = visible, pinky -> thumb as in the file
};

// `folder` is the sequence folder name (e.g. "P1"), checked against the "./CVAR/Pk/" prefix.
std::vector<CvarJointLabel> parse_cvar_joints(std::string_view text, std::string_view file_name, std::string_view folder);
// Visible joint indices per frame name (frames with an empty list are absent).
std::vector<std::pair<std::string, std::vector<int>>> parse_cvar_visibility(std::string_view text, std::string_view file_name,
                                                                            std::string_view folder);
std::vector<std::pair<std::string, std::vector<CvarZOrder>>> parse_cvar_zorder(std::string_view text, std::string_view file_name,
                                                                               std::string_view folder);
std::vector<std::string> parse_cvar_subset(std::string_view text, std::string_view file_name, std::string_view folder);
// Fingertip visibility flags per frame, in the file's order (a frame listed twice is returned twice).
std::vector<CvarFingertipVisibility> parse_cvar_fingertip_visibility(std::string_view text, std::string_view file_name,
                                                                    std::string_view folder);

}  // namespace hf::datasets
