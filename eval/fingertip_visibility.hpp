#pragma once
// Fingertip visibility annotations in the format of CVAR's visible_fingertips.txt (added by the
// OpenARK_test authors): one line per frame, the image file name then five flags (1 = visible) in
// the order of the folder's fingertips.txt, pinky -> thumb. They are returned thumb first, the
// order of BenchmarkJoints::fingertips.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace hf::eval {

using FingertipFlags = std::array<std::uint8_t, 5>;  // thumb, index, middle, ring, pinky

struct FingertipVisibility {
  // Key: "<folder>/<frame number>", e.g. "P1/000000", where folder is the name of the folder
  // holding the annotation file.
  std::map<std::string, FingertipFlags> frames;
  // Flags of a frame given its id or image path ("P1/000000", "./CVAR/P1/000000_depth.png");
  // nullptr when not annotated.
  const FingertipFlags* find(const std::string& frame_id) const;
};

// Reads one or more files into one table; throws hf::Error naming the file and line for a line
// that is not a name and five 0/1 flags, and for a frame listed twice.
void read_fingertip_visibility(const std::filesystem::path& path, FingertipVisibility& into);

}  // namespace hf::eval
