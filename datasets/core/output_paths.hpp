#pragma once
// Every tool checks its paths before it writes anything: an output that is one of its inputs (or
// another of its outputs) would destroy the input, silently, when the atomic rename lands on it.
// Existing files are compared by identity (std::filesystem::equivalent: links and other spellings
// of the same file), paths not yet made by their weakly canonical form. Flags left empty are skipped.
#include <filesystem>
#include <string>
#include <vector>

namespace hf::core {

struct PathFlag {
  std::string flag;  // as the user typed it: "--out", "--pred base", "out (config)"
  std::filesystem::path path;
};

struct OutputPaths {
  std::vector<PathFlag> files = {};    // written (atomically) under exactly this name
  std::vector<PathFlag> folders = {};  // files are written into it; inputs may live inside it
  std::vector<PathFlag> replaced_folders = {};  // made whole elsewhere and moved over: nothing inside survives
};

// Throws hf::core::Error naming both flags and the path when an output file is an input, the
// temporary `<output>.tmp` of an output is an input, two outputs are the same path, an output file
// is an existing folder, an output folder is an existing non-folder, an output folder is an input,
// or a replaced folder holds an input.
void check_outputs_distinct(const std::vector<PathFlag>& inputs, const OutputPaths& outputs);

// A name from a flag or a file that is joined under an output folder: refuses empty names,
// absolute paths and any ".." component, so nothing is written outside the folder.
std::filesystem::path checked_relative_name(const std::string& what, const std::string& name);

}  // namespace hf::core
