#pragma once
// Depth sensor noise for synthetic frames, after the ToF and structured-light error models used for
// hand data:
//   - depth-dependent Gaussian noise, sigma(z) = sigma_base_mm + sigma_quadratic_mm * (z / 1 m)^2
//     (Khoshelham & Oude Elberink, Sensors 2012, for structured light; ToF noise grows likewise);
//   - quantisation: ToF to a fixed step; structured light to the depth step of one disparity step,
//     dz = z^2 * disparity_step_px / (f_px * baseline_mm) (same paper, Eq. 10);
//   - missing pixels at grazing angles (the surface normal more than grazing_angle_deg from the view
//     ray; the normal comes from the clean depth's own gradient, as a sensor sees the surface, so the
//     noise needs no renderer normals and treats hand, plane and distractors alike) and at silhouette
//     edges (a 4-neighbour is missing or lies more than edge_jump_mm away);
//   - flying pixels at silhouette edges: the depth slides towards the far side of the jump;
//   - random dropout.
// Missing pixels become invalid (each dataset's own invalid sentinel is applied when it is written).
// Dropped hand pixels are relabelled background (no measurement); flying pixels are relabelled
// unlabelled, since they belong to no surface.
#include "datasets/camera.hpp"
#include "datasets/core/random_stream.hpp"
#include "datasets/depth_image.hpp"
#include "datasets/frame.hpp"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hf::labeling {

struct DepthNoiseSettings {
  std::string model = "tof";  // tof, structured_light, none
  double sigma_base_mm = 1.0;
  double sigma_quadratic_mm = 1.5;
  double quantisation_mm = 1.0;       // tof: the depth step
  double disparity_step_px = 0.125;   // structured light: 1/8 pixel sub-disparity
  double baseline_mm = 75.0;          // structured light: projector-camera baseline
  double grazing_angle_deg = 78.0;
  double grazing_drop_probability = 0.7;
  double edge_jump_mm = 25.0;
  double edge_drop_probability = 0.25;
  double flying_pixel_probability = 0.25;
  double flying_pixel_spread_mm = 80.0;  // how far a flying pixel slides when the far side is empty
  double dropout_probability = 0.002;

  // The preset for a sensor model: "tof" (Creative / Intel ToF of ICVL, CVAR, Dexter1), or
  // "structured_light" (PrimeSense of NYU), "none". Throws hf::core::Error for another name.
  static DepthNoiseSettings preset(const std::string& model);
  nlohmann::json to_json() const;
  void validate() const;
};

// The noise model's choice for a camera preset: structured light for nyu, tof otherwise.
std::string default_noise_model(const datasets::Camera& camera);

// The noise model prepared for one camera: the per-column and per-row view-ray components the
// grazing-angle test needs. apply() keeps no state, so threads may share a model.
class DepthNoiseModel {
 public:
  DepthNoiseModel() = default;
  DepthNoiseModel(DepthNoiseSettings settings, const datasets::Camera& camera);
  const DepthNoiseSettings& settings() const { return settings_; }
  // As apply_depth_noise(settings(), camera, ...); throws hf::core::Error when `depth` is not the camera's size.
  void apply(core::FrameRandomStream& rng, datasets::DepthImage& depth, datasets::PartLabelImage* parts) const;

 private:
  DepthNoiseSettings settings_;
  datasets::Camera camera_;
  std::vector<float> ray_x_, ray_y_;  // Camera::ray_direction(u, v) = (ray_x_[u], ray_y_[v], 1)
};

// Applies the noise in place. `parts` is relabelled as described above and may be null. Pixels are
// visited in a fixed order, so the result depends only on the rng's stream.
void apply_depth_noise(const DepthNoiseSettings& settings, const datasets::Camera& camera, core::FrameRandomStream& rng, datasets::DepthImage& depth,
                       datasets::PartLabelImage* parts);

}  // namespace hf::labeling
