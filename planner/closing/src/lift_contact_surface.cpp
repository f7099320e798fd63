// Surface parameters of a lift-test contact (see lift_contact_surface.hpp).
#include "planner/closing/lift_contact_surface.hpp"

namespace planner::closing {

dSurfaceParameters lift_contact_surface(const GraspContactModel& contact_model,
                                        const LiftTestConfig& config, std::size_t link,
                                        const Vector3& p_Link) noexcept {
  dSurfaceParameters surface{};
  surface.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
  surface.mu = contact_model.link_friction(link);
  surface.soft_cfm = config.contact_cfm;
  surface.soft_erp = config.contact_erp;
  if (config.soft_contact_spin_friction && contact_model.is_soft(link, p_Link)) {
    // ODE reads rho2 and rhoN only with dContactAxisDep, which is also the
    // flag that makes it read mu2: without it rho (0 here) would be used for
    // the spin axis too and no spin friction would act.
    surface.mode |= dContactRolling | dContactAxisDep;
    surface.mu2 = surface.mu;
    surface.rho = 0.0;  // no rolling resistance: only spin about the normal
    surface.rho2 = 0.0;
    surface.rhoN = surface.mu * contact_model.soft_torsion_radius_m();
  }
  return surface;
}

}  // namespace planner::closing
