// Parameters of one closing check (approach to contact, then close every
// finger DOF until contact or limit). Defaults follow the reference where it
// has a number (graspit-planner.md §3, §5) and say why where it does not.
#pragma once

#include <cstddef>
#include <cstdint>

namespace planner::closing {

struct ClosingConfig {
  // Move along the approach direction until something touches, at most this
  // far; kept only if the palm touched (the reference's approachToContact).
  bool approach_to_contact = true;
  double approach_max_m = 0.030;
  // A contact is located to within this much motion of the touching link
  // (the reference bisects to 0.5 x its 0.2 mm threshold).
  double contact_tolerance_m = 1e-4;
  // Conservative advancement: a step moves each link at most this fraction of
  // its clearance to the object (from the signed-distance field) ...
  double advancement_fraction = 0.9;
  // ... never more than this (so fingers cannot pass through each other or
  // through thin parts far from the object, where the field is coarse) ...
  double max_step_motion_m = 0.010;
  // ... and never less than this, so a closing near a surface still moves
  // and the collision check plus bisection finish the job. The clearance
  // bound reaches 0 within about a sample cover (~4 mm at 6 mm spacing) of
  // the surface, so the last millimetres go at this step; 2 mm instead of
  // 0.5 mm took the closing_verdicts set (565 closings) from 90 to 49 steps
  // per closing with no acceptance verdict changed (8 closings capped at
  // 400 steps now converge; 2 force-closure verdicts at epsilon < 0.01 flip).
  // Such a step is checked by ODE at its end only: it cannot pass wholly
  // through anything thicker than 2 mm minus the link's own thickness along
  // its motion (every link shape of the built-in hands is at least 10 mm
  // thick), and the fine-step reference test (closing_reference_test.cpp)
  // finds the same first contacts on thin-part solids.
  double min_step_motion_m = 0.002;
  // Spacing of the link surface samples the clearance is measured at (links
  // over the per-link point budget get a coarser one); every clearance is
  // reduced by how far the link surface can be from its samples.
  double sample_spacing_m = 0.006;
  // Bounded work: every placed posture (an FK and a collision query) counts
  // as a step; a closing stopping at a cap is reported as capped.
  std::size_t max_steps = 400;
  std::int64_t time_budget_ns = 20'000'000;
};

}  // namespace planner::closing
