#pragma once
// The evaluator's table of fingertip visibility, from CVAR's visible_fingertips.txt files (added by
// the OpenARK_test authors; read by datasets/cvar_labels.hpp, the parser the CVAR loader uses): one
// line per frame, the image file name then five flags (1 = visible) in the order of the folder's
// fingertips.txt, pinky -> thumb. They are kept thumb first, the order of BenchmarkJoints::fingertips.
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

// Adds one file's frames to the table (several files make one table); throws hf::core::Error naming the file and line for a
// line that is not a name and five 0/1 flags, a name outside the file's folder, and a frame listed
// twice.
void read_fingertip_visibility(const std::filesystem::path& path, FingertipVisibility& into);

}  // namespace hf::eval
