#pragma once
// The probe offsets of a forest are pixel·metres of its training camera: an offset u lands
// u / I(x) pixels from x on that camera. The same metric offset on a camera of focal lengths
// (fx_f, fy_f) spans fx_f / fx_train times as many pixels across and fy_f / fy_train times as many
// down, so every probe of a frame is scaled by those two ratios (pinhole projection: pixels =
// f · metres / depth). They are computed in double and rounded once to float; on the training
// camera both are exactly 1.0f and every product with them is the product without them, so the
// walks reach the same leaves as before the ratios existed. The file format
// (hand_part_forest_file.hpp) and a dependency-free reader rely on this arithmetic as written.
#include "datasets/camera.hpp"

#include <string>

namespace hf::forest {

struct ProbeRatios {
  float x = 1.0f, y = 1.0f;  // f_frame / f_train across (fx) and down (fy); 1: the training camera
  bool operator==(const ProbeRatios&) const = default;
};

inline ProbeRatios probe_ratios(const datasets::Camera& frame, const datasets::Camera& training) {
  return {static_cast<float>(frame.fx_px / training.fx_px), static_cast<float>(frame.fy_px / training.fy_px)};
}

// Throws hf::core::Error naming `where` and the field (its HDF5 attribute name, camera_hdf5.hpp)
// unless the focal lengths are finite and positive, the principal point finite and the size at
// least one pixel: what a camera needs to be a training camera that ratios are taken against.
void check_training_camera(const datasets::Camera& camera, const std::string& where);

}  // namespace hf::forest
