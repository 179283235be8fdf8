#pragma once
// The community text format for joint annotations and predictions: one frame per line,
// J x (u, v, d) with u, v in pixels and d in millimetres, tokens separated by any whitespace
// (ICVL's copies end lines with " \r\r\n"). A line may start with an image name
// ("test_seq_1/image_0000.png", "./CVAR/P1/000000_depth.png"). A first line holding a single
// integer is a frame-count header (CVAR's joint.txt) and must match the number of frame lines.
// Values "nan" mark a missing prediction. Blank lines are ignored. Some published prediction files
// hold camera-frame xyz in mm instead (e.g. the community collection's CVPR18_ICVL_denseReg_ori.txt:
// an image name and 48 xyz values per line); they are the same text with TextJointFormat::kXyz.
#include "datasets/camera.hpp"
#include "datasets/pose_set.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace hf::datasets {

// What the three numbers of a joint are: u px, v px, d mm (the community format) or x, y, z in mm
// in the camera's convention (y down unless the camera is y-up, like the ground truth's xyz).
enum class TextJointFormat { kUvd, kXyz };
// "uvd", "xyz"; throws hf::core::Error naming both for anything else.
TextJointFormat text_joint_format(const std::string& name);

struct UvdTable {
  std::string source;  // the file it was read from, for errors that name it
  int joint_count = 0;
  std::vector<std::string> frame_names;  // one per frame; empty strings when the file has none
  std::vector<double> uvd;               // frame-major: [frame][joint][u, v, d]
  std::vector<int> source_lines;         // 1-based line number of each frame in the file
  std::size_t size() const { return frame_names.size(); }
  const double* frame(std::size_t f) const { return uvd.data() + f * 3 * joint_count; }
};

// Reads a community-format file with `joint_count` joints per line. Throws hf::core::Error naming the
// file and the line for a wrong value count, a token that is not a number, a header mismatch, or a
// joint outside the physical limits (physical_limits.hpp; "nan" is a missing joint, not an error).
// With kXyz the values are checked as xyz (physical_limits.hpp) and the messages say x, y, z.
UvdTable read_uvd_file(const std::filesystem::path& path, int joint_count, TextJointFormat format = TextJointFormat::kUvd);

// Writes the same format (frame names first when present, "%.6g"-style shortest round-trip
// numbers, "\n" line ends), atomically.
void write_uvd_file(const std::filesystem::path& path, const UvdTable& table);

// Sequence of a frame from its image name: the parent folder ("test_seq_1/image_0000.png" ->
// "test_seq_1", "./CVAR/P1/000000_depth.png" -> "P1"), else `fallback`.
std::string sequence_of_frame_name(const std::string& frame_name, const std::string& fallback);

// uvd -> xyz through `camera`. A joint is invalid when any value is not finite; for ground truth
// (`depth_must_be_positive`) also when d <= 0 (the all-zero rows of missing joints). A prediction
// with finite d <= 0 is an error naming the file, line and joint: no joint lies at or behind the
// camera, and "nan" is how the format says "no prediction".
PoseSet pose_set_from_uvd(const UvdTable& table, const Camera& camera, const std::string& joint_set,
                          const std::string& fallback_sequence, bool depth_must_be_positive);

// A table read with kXyz as a pose set (no projection); "nan" joints are invalid, a z <= 0 an error
// naming the file, line and joint.
PoseSet pose_set_from_xyz(const UvdTable& table, const std::string& joint_set, const std::string& fallback_sequence);

// Of the finite joints of a table read as uvd, the fraction whose (u, v) falls outside `camera`'s
// image. Predictions of a hand in the image keep it near 0; xyz in mm read as uvd put every joint left
// of or above the image centre at negative u or v (about half of a centred hand's joints).
double fraction_outside_image(const UvdTable& table, const Camera& camera);

}  // namespace hf::datasets
