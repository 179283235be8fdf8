#pragma once
// A forced tracking failure, for the recovery experiment of the guided-optimisation paper (Fig. 13):
// mid-sequence the tracker's state is replaced by a wrong pose and the frames it takes to come back
// are counted. The wrong pose here is the tracked hand itself turned rigidly by `roll_deg` about the
// camera's optical axis (z) through the palm's frame origin (the wrist), at rest: the skeleton, its
// limits and the hand's depth stay valid, so only the tracker's search can undo it (the lost-track
// test of cdo_tracker.hpp, or the points' pull over the following frames).
#include "models/cdo/hand_bodies.hpp"

namespace hf::cdo {

// Throws hf::core::Error for a roll outside [-180, 180] degrees or a hand without bodies.
HandBodies turned_about_view_axis(const HandBodies& hand, double roll_deg);

}  // namespace hf::cdo
