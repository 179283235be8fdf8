#pragma once
// The simulation's settings, with units in their names and a checked range each (solver_settings.cpp
// states the ranges; cdo_settings.hpp reads them from the [solver] table of a TOML file).
namespace hf::cdo {

struct SolverSettings {
  double frame_rate_hz = 30;         // simulated time per frame = 1 / frame_rate_hz
  int substeps_per_frame = 8;        // time steps per frame, each with fresh closest points and contacts
  int iterations_per_substep = 4;    // projected Gauss-Seidel sweeps per step over every row
  int skeleton_iterations = 8;       // then sweeps over the rigid rows only (contacts, joints, limits)
  int position_iterations = 8;       // after integration: projections of the positions onto the rigid rows
  double density_g_per_mm3 = 1.1e-3; // soft tissue and bone (~1.1 g/cm³); masses follow volume
  double point_stiffness_hz = 30;
  double point_damping_ratio = 1;
  double point_max_delta_velocity_mm_per_s = 1000;  // cap of all of a body's point impulses together, per step, as its velocity change
  bool point_visible_surface = false;  // point targets on the camera-facing half of each body (body_shape.hpp)
  double joint_baumgarte = 0.2;
  bool collisions = true;
  double contact_slop_mm = 0.5;
  double contact_margin_mm = 2;
  double linear_damping_per_s = 10;   // velocities carried across frames decay at this rate
  double angular_damping_per_s = 10;

  double step_s() const { return 1.0 / (frame_rate_hz * substeps_per_frame); }
  // Throws hf::core::Error naming `who` and the setting for a value out of its range.
  void check(const char* who) const;
};

}  // namespace hf::cdo
