#pragma once
// Point-to-surface constraints (guided-optimisation paper §5): each cloud point p labelled by the
// forest as part L pulls the closest surface point s of body L (recomputed at every step, closed
// form: body_shape.hpp) towards itself along n = (p - s)/|p - s|:
//   C = n·(s - p) = -|p - s|,   Ċ = n·(v + ω × (s - x)),   J = [n, (s - x) × n].
// Rows are soft (stiffness and damping ratio, constraint_row.hpp), so many points on one body find
// their least-squares compromise instead of fighting, and each row's impulse is capped at
// m_eff · max_delta_velocity / n_b, n_b the body's point count, so that all of a body's points
// together change its velocity by about max_delta_velocity per step at most (Melax et al., "Dynamics based 3D skeletal hand tracking", GI 2013,
// whose surface constraints the guided-optimisation simulation follows: noisy or mislabelled points
// must not overpower the joints).
#include "models/cdo/constraint_row.hpp"
#include "models/cdo/hand_bodies.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hf::cdo {

struct LabelledPoint {
  Eigen::Vector3d xyz_mm;
  std::uint8_t body = 0;  // hand part = body index, < kBodyCount
};

struct PointRowSettings {
  double step_s = 1.0 / 240;
  double stiffness_hz = 30;
  double damping_ratio = 1;
  double max_delta_velocity_mm_per_s = 500;
  bool visible_surface = false;  // targets on the camera-facing half of the body (body_shape.hpp)
};

// One row per point (none for a point already on its surface).
void add_point_rows(const HandBodies& hand, const std::vector<LabelledPoint>& points, const PointRowSettings& settings,
                    std::vector<ConstraintRow>& rows);

// Mean distance of the points to their bodies' surfaces (the tracker's fit residual), the
// camera-facing halves when `visible_surface`.
double mean_surface_distance_mm(const HandBodies& hand, const std::vector<LabelledPoint>& points, bool visible_surface);

}  // namespace hf::cdo
