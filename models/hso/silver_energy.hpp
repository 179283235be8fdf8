#pragma once
// HSO's silver energy (Tang et al. 2015, Eq. 2–4): a cheap score of a partial pose from the
// positions of its children c_k alone, no rendering:
//   E_silver = Σ_k [ E_sil(c_k) + E_depth(c_k) ]                                         (Eq. 2)
//   E_sil(c)   = min(DT(π(c)), τ_D) / τ_D, DT the silhouette's distance transform (px), 1 off the
//                image; a child outside the silhouette pays its distance, truncated at τ_D   (Eq. 3)
//   E_depth(c) = on the silhouette, with Δ = z_c − D(π(c)) (D the observed depth):
//                min(1, (−Δ − τ1) / α) when Δ < −τ1 (in front of the visible surface),
//                min(1, (Δ − τ2) / α)  when Δ > τ2 (deeper than a hand is thick),
//                0 in the safe zone −τ1 ≤ Δ ≤ τ2; 0 off the silhouette (E_sil pays there)  (Eq. 4)
// τ1 is `wrist_tau1_mm` for the wrist (layer 1) and `tau1_mm` for every other joint. Each term is
// in [0, 1] per child, so a child off the hand costs as much as one far in front of it.
#include "models/hso/hso_settings.hpp"
#include "models/hso/observed_frame.hpp"

#include <Eigen/Core>
#include <span>

namespace hf::hso {

// The energy of one child at `xyz_mm` (camera frame) with safe zone τ1 = `tau1_mm`.
double silver_child_energy(const ObservedFrame& frame, const Eigen::Vector3d& xyz_mm, double tau1_mm, const SilverSettings& s);
// Eq. 2 over `children`; `wrist` picks wrist_tau1_mm.
double silver_energy(const ObservedFrame& frame, std::span<const Eigen::Vector3d> children, bool wrist, const SilverSettings& s);

}  // namespace hf::hso
