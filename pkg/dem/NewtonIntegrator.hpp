// Integration of the equations of motion (leapfrog), with Cundall's non-viscous damping (documentation §2.1.5).
#pragma once

#include "core/Scene.hpp"

namespace yade {

class NewtonIntegrator : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(NewtonIntegrator, GlobalEngine, "Engine integrating newtonian motion equations.",
	        ((Real, damping, 0.2, 0, "damping coefficient for Cundall's non viscous damping (see :ref:`NumericalDamping` and [Chareyre2005]_)"))
	        ((Vector3r, gravity, (Vector3r::Zero()), 0, "Gravitational acceleration (effectively replaces GravityEngine)."))
	        ((Real, maxVelocitySq, 0, Attr::noSave, "store square of max. velocity, for informative purposes; computed again at every step. |yupdate|"))
	        ((bool, exactAsphericalRot, true, 0, "Enable more exact body rotation integrator for :yref:`aspherical bodies<Body.aspherical>` *only*, using formulation from [Allen1989]_, pg. 89."))
	        ((Matrix3r, prevVelGrad, (Matrix3r::Zero()), 0, "Store previous velocity gradient (:yref:`Cell::velGrad`) to track acceleration. |yupdate|"))
	        ((int, mask, -1, 0, "If mask defined and the bitwise AND between mask and body's groupMask gives 0, the body will not move/rotate. Velocities and accelerations will be calculated not paying attention to this parameter."))
	        ((bool, densityScaling, false, 0, "if True, then density scaling [Pfc3dManual30]_ will be applied in order to have a critical timestep equal to :yref:`GlobalStiffnessTimeStepper::targetDt` for all bodies. This option makes the simulation unrealistic from a dynamic point of view, but may speedup quasistatic simulations. In rare situations, it could be useful to not set the scalling factor automatically for each body (which the time-stepper does). In such case revert :yref:`GlobalStiffnessTimeStepper.densityScaling` to False."))
	        ((bool, kinSplit, false, 0, "Whether to separately track translational and rotational kinetic energy."))
	        ((bool, dampGravity, true, 0, "By default, numerical damping applies to ALL forces, even gravity. If this option is set to false, then the gravity forces calculated based on NewtonIntegrator.gravity are excluded from the damping calculation. This option has no effect on gravity forces added by GravityEngine."))
	        ((bool, warnNoForceReset, true, 0, "Warn when forces were not resetted in this step by :yref:`ForceResetter`; this mostly points to :yref:`ForceResetter` being forgotten incidentally and should be disabled only with a good reason.")));
	void action() override;
	bool keepsKinematics() const override { return true; }

private:
	EnergyTracker::Slot kinIx, kinTransIx, kinRotIx, dampIx, gravIx;
};

}  // namespace yade
