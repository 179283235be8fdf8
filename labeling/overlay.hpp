#pragma once
// Overlay images for people to look at: depth as grey (near = bright), part colours blended over the
// labelled pixels (datasets/hand_parts.hpp colours; unlabelled pixels grey), and joints as dots
// joined along their layout's parent links.
#include "datasets/frame.hpp"

#include <filesystem>
#include <string>

namespace hf::labeling {

struct OverlaySettings {
  int upscale = 2;               // nearest-neighbour enlargement, so joints and parts are easy to see
  double part_opacity = 0.6;
  bool draw_joints = true;
  bool draw_parts = true;
};

// Writes `frame` (depth, its parts when present, its joints) as a PNG, atomically. Throws hf::core::Error
// naming the file when it cannot be encoded or written.
void write_overlay_png(const datasets::Frame& frame, const std::filesystem::path& path, const OverlaySettings& settings = {});

// The same image as encoded PNG bytes.
std::string encode_overlay_png(const datasets::Frame& frame, const OverlaySettings& settings = {});

}  // namespace hf::labeling
