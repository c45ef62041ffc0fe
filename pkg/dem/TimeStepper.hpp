// Time steppers: engines that set O.dt while the simulation runs (O.dynDt).
#pragma once

#include "core/Scene.hpp"

namespace yade {

class TimeStepper : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(TimeStepper, GlobalEngine, "Engine defining time-step (fundamental class)",
	        ((bool, active, true, 0, "is the engine active?"))
	        ((unsigned, timeStepUpdateInterval, 1, 0, "dt update interval")));
	bool isActivated() override { return active && (scene->iter % std::max(1u, timeStepUpdateInterval) == 0); }
};

class GlobalStiffnessTimeStepper : public TimeStepper {
public:
	YADE_CLASS_BASE_DOC_ATTRS(GlobalStiffnessTimeStepper, TimeStepper, "An engine assigning the time-step as a fraction of the minimum eigen-period in the problem. The derivation is detailed in the chapter on `DEM formulation <https://www.yade-dem.org/doc/formulation.html#dem-simulations>`_. The viscEl option enables to evaluate the timestep in a similar way for the visco-elastic contact law :yref:`Law2_ScGeom_ViscElPhys_Basic`, more detail in :yref:`GlobalStiffnessTimestepper::viscEl`. ",
	        ((Real, defaultDt, -1, 0, "used as the initial value of the timestep (especially useful in the first steps when no contact exist). If negative, it will be defined by :yref:`utils.PWaveTimeStep` * :yref:`GlobalStiffnessTimeStepper::timestepSafetyCoefficient`"))
	        ((Real, maxDt, math::maxReal(), 0, "if positive, used as max value of the timestep whatever the computed value"))
	        ((Real, previousDt, math::maxReal(), 0, "last computed dt |yupdate|"))
	        ((Real, timestepSafetyCoefficient, 0.8, 0, "safety factor between the minimum eigen-period and the final assigned dt (less than 1)"))
	        ((bool, densityScaling, false, 0, "|yupdate| don't modify this value if you don't plan to modify the scaling factor manually for some bodies. In most cases, it is enough to set :yref:`NewtonIntegrator::densityScaling` and let this one be adjusted automatically."))
	        ((Real, targetDt, 1, 0, "if :yref:`NewtonIntegrator::densityScaling` is active, this value will be used as the simulation  timestep and the scaling will use this value of dt as the target value. The value of targetDt is arbitrary and should have no effect in the result in general. However if some bodies have imposed velocities, for instance, they will move more or less per each step depending on this value."))
	        ((bool, viscEl, false, 0, "To use with :yref:`ViscElPhys`. if True, evaluate separetly the minimal timestep due to the elastic and the viscous contributions, and take the minimum of both.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
	// the critical step of the current contact network (sqrt(2) min sqrt(m/K) over bodies and DOFs); infinity if none
	Real computeCriticalDt() const;
};

// Scene-wide measures used from Python (utils) and by engines.
namespace shop {
	Real PWaveTimeStep(const Scene& s);
	Real unbalancedForce(Scene& s, bool useMaxForce);
	Real kineticEnergy(const Scene& s, int* maxId = nullptr);
	// utils.flipCell: the periodic cell's base vectors replaced by integer combinations of them (hSize := hSize (I +
	// flip), the same lattice: nothing moves), the interactions' cellDist adjusted so that each keeps its image; flip
	// zero: the combination nearest to the axes; returns the flip done (zero: none)
	Matrix3r flipCell(Scene& s, const Matrix3r& flip);
}

}  // namespace yade
