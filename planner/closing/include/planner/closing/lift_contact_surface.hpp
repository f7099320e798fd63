// ODE surface parameters of one hand-object contact in the lift test:
// Coulomb friction from the material pair of the link, the configured soft
// ERP/CFM, and spin (torsional) friction where the hand marks the region
// soft, so the simulation resists what the soft-finger quality model
// counts on (up to mu * torsion radius * normal force about the normal).
// Without it a pinch that epsilon rates as holding pivots freely in ODE.
#pragma once

#include <ode/ode.h>

#include <cstddef>

#include "planner/closing/grasp_contacts.hpp"
#include "planner/closing/lift_test.hpp"
#include "planner/core/pose.hpp"

namespace planner::closing {

// p_Link: the contact point in the link's frame (picks the soft or hard
// virtual contact region nearest to it). \note real-time safe.
dSurfaceParameters lift_contact_surface(const GraspContactModel& contact_model,
                                        const LiftTestConfig& config, std::size_t link,
                                        const Vector3& p_Link) noexcept;

}  // namespace planner::closing
