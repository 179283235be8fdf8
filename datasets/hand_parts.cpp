#include "datasets/hand_parts.hpp"

namespace hf::datasets {

std::string_view part_name(std::uint8_t label) {
  static constexpr std::array<std::string_view, 18> names = {
      "palm",    "thumb_1",  "thumb_2",  "thumb_3", "index_1", "index_2", "index_3", "middle_1",   "middle_2",
      "middle_3", "ring_1",  "ring_2",   "ring_3",  "pinky_1", "pinky_2", "pinky_3", "forearm", "background"};
  if (label < names.size()) return names[label];
  return "unlabelled";
}

std::array<std::uint8_t, 3> part_colour(std::uint8_t label) {
  static constexpr std::array<std::array<std::uint8_t, 3>, 18> colours = {{
      {230, 230, 230},                                  // palm
      {255, 60, 60}, {200, 30, 30}, {140, 10, 10},      // thumb
      {255, 170, 40}, {215, 125, 10}, {160, 85, 0},     // index
      {250, 240, 60}, {200, 190, 20}, {140, 130, 0},    // middle
      {70, 220, 90}, {30, 165, 55}, {10, 110, 30},      // ring
      {70, 150, 255}, {40, 95, 215}, {20, 50, 160},     // pinky
      {180, 90, 220},                                   // forearm
      {0, 0, 0},                                        // background
  }};
  if (label < colours.size()) return colours[label];
  return {90, 90, 90};
}

}  // namespace hf::datasets
