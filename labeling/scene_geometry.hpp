#pragma once
// Optional scene around the synthetic hand, for the egocentric AR case: a table or a wall plane that
// the hand touches, and distractor blobs (spheres). They are traced analytically per pixel and merged
// with the rendered hand by depth; their pixels are labelled background.
//   table - a plane whose normal points up in the image, tilted towards the camera by
//           table_tilt_deg, moved to touch the hand's lowest vertex along that normal;
//   wall  - a plane facing the camera (tilted by wall_tilt_deg about the image x axis), touching the
//           hand's farthest vertex.
#include "datasets/camera.hpp"
#include "datasets/core/random_stream.hpp"
#include "labeling/hand_renderer.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace hf::labeling {

struct SceneSettings {
  std::string plane = "none";  // none, table, wall
  double plane_probability = 1.0;  // fraction of frames that get the plane
  double table_tilt_deg = 50.0;
  double wall_tilt_deg = 0.0;
  double plane_gap_mm = 0.0;   // 0: the hand touches the plane
  int distractor_count = 0;    // spheres per frame
  double distractor_radius_min_mm = 15.0, distractor_radius_max_mm = 60.0;
  double distractor_depth_min_mm = 200.0, distractor_depth_max_mm = 900.0;

  nlohmann::json to_json() const;
  void validate() const;
};

// Traces the scene for `camera` and merges it into `frame` (depth, parts, normals when present).
// Uses the renderer's posed vertices to place the plane.
void add_scene_geometry(const SceneSettings& settings, const datasets::Camera& camera, const HandRenderer& renderer, core::FrameRandomStream& rng,
                        RenderedFrame& frame);

}  // namespace hf::labeling
