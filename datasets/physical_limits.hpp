#pragma once
// What a value read from a data file can physically be (issue 14): every loader, label parser, pack,
// prediction and model reader checks against these, and a value outside is an error naming the file,
// the frame and the field rather than a joint at infinity or a NaN pose downstream.
#include "datasets/camera.hpp"

#include <Eigen/Core>
#include <string_view>

namespace hf::datasets {

// Depth of a reading or a joint, mm: (0, 10 m]. Hand-pose depth sensors (structured light, ToF,
// Kinect v2) range to at most 8 m; 0 is the files' "no reading". Beyond 10 m is corrupt data.
inline constexpr double kMaxDepthMm = 10'000;
// A joint's lateral coordinates, mm: |x|, |y| <= 10 m. At the largest depth a 180-degree field of
// view cannot reach further sideways than the depth itself.
inline constexpr double kMaxLateralMm = 10'000;
// Image sides, px: [1, 32768], PNG decoding's own bound (image_io.cpp); no depth sensor comes close.
inline constexpr int kMaxImageSidePx = 1 << 15;
// Pixel coordinates of an annotated or predicted joint, px: |u|, |v| <= 32768. Joints may lie a little
// outside the image (a fingertip past the border), never further than one more image side.
inline constexpr double kMaxPixelCoordinatePx = 1 << 15;
// Focal length, px: (0, 100000]. A 1-px-wide field of view at VGA is about 30000 px; depth cameras
// lie between 200 and 1100.
inline constexpr double kMaxFocalPx = 100'000;

// Throws hf::core::Error "<where>: <field> is <value>, outside <range>" unless fx, fy are finite in
// (0, kMaxFocalPx], the size in [1, kMaxImageSidePx] and the principal point inside the image
// ([0, width] x [0, height]: the optical axis meets the sensor).
void check_camera(const Camera& camera, std::string_view where);
// A valid joint: finite, z in (0, kMaxDepthMm], |x|, |y| <= kMaxLateralMm.
void check_joint_xyz(const Eigen::Vector3d& xyz_mm, std::string_view where, std::string_view field);
// An annotated or predicted (u px, v px, d mm): |u|, |v| <= kMaxPixelCoordinatePx, d <= kMaxDepthMm.
// The sign of d is the caller's rule (ground truth: d <= 0 marks a missing joint).
void check_joint_uvd(const Eigen::Vector3d& uvd, std::string_view where, std::string_view field);

}  // namespace hf::datasets
