#pragma once
// The fixed set of hand parts used for labelling: the palm, three segments for each digit (the
// 16 rigid bodies of the guided-optimisation paper's hand model) and the forearm, plus the two
// non-part values of a label image.
//
//   0 palm | 1-3 thumb (metacarpal, proximal, distal) | 4-6 index (proximal, intermediate,
//   distal) | 7-9 middle | 10-12 ring | 13-15 pinky | 16 forearm | 17 background | 255 unlabelled
//
// A digit segment is the bone from its rig joint to that joint's child, so part labels, skin
// weights and capsule bodies all refer to the same rig joints.
#include <array>
#include <cstdint>
#include <string_view>

namespace hf::datasets {

enum class HandPart : std::uint8_t {
  kPalm = 0,
  kThumb1, kThumb2, kThumb3,
  kIndex1, kIndex2, kIndex3,
  kMiddle1, kMiddle2, kMiddle3,
  kRing1, kRing2, kRing3,
  kPinky1, kPinky2, kPinky3,
  kForearm = 16,
  kBackground = 17,
  kUnlabelled = 255,
};

inline constexpr int kHandPartCount = 16;        // palm + 15 digit segments
inline constexpr int kLabelledPartCount = 17;    // + forearm
inline constexpr std::uint8_t kBackgroundLabel = 17;
inline constexpr std::uint8_t kUnlabelledLabel = 255;

constexpr std::uint8_t part_id(HandPart p) { return static_cast<std::uint8_t>(p); }
// digit 0 thumb .. 4 pinky, segment 0 proximal-most .. 2 distal.
constexpr HandPart digit_part(int digit, int segment) { return static_cast<HandPart>(1 + 3 * digit + segment); }

std::string_view part_name(std::uint8_t label);  // "palm", "thumb_1", ..., "forearm", "background", "unlabelled"
// A distinct colour per label (RGB), for overlays.
std::array<std::uint8_t, 3> part_colour(std::uint8_t label);

}  // namespace hf::datasets
