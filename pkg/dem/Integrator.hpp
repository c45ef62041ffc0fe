// Integrators of the equations of motion other than NewtonIntegrator (documentation §2.3.3): the Integrator interface,
// whose `slaves` compute the forces for a given state, and the adaptive RungeKuttaCashKarp54Integrator; and the
// collider the documentation pairs with them.
#pragma once

#include "pkg/common/Collider.hpp"
#include "pkg/dem/TimeStepper.hpp"

namespace yade {

class Integrator : public TimeStepper {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Integrator, TimeStepper, "Integration Engine Interface.\n\nIt replaces :yref:`NewtonIntegrator` in :yref:`O.engines<Omega.engines>`: the engines that compute the forces on the bodies for a given state (:yref:`ForceResetter`, a collider, :yref:`InteractionLoop`, :yref:`GravityEngine`, ...) are its :yref:`slaves<Integrator.slaves>`, run at every evaluation of the derivatives of the state.",
	        ((std::vector<std::shared_ptr<Engine>>, slaveEngines, , Attr::hidden, "The slaves, group after group (Python's :yref:`slaves<Integrator.slaves>`)."))
	        ((std::vector<int>, slaveGroups, , Attr::hidden, "The number of engines of each group of slaveEngines."))
	        ((long, integrationsteps, 0, 0, "all integrationsteps count as all succesfull substeps"))
	        ((Real, maxVelocitySq, (math::NaN()), 0, "store square of max. velocity, for informative purposes; computed again at every step. |yupdate|")));
	// (an integrator runs in every step it is active, whatever timeStepUpdateInterval)
	bool isActivated() override { return active; }
	// the state of the bodies it integrates: per body position, velocity, orientation (w, x, y, z), angular velocity
	static constexpr int perBody = 13;
	void                 getState(std::vector<Real>& x) const;
	void                 setState(const std::vector<Real>& x);
	// the derivatives at time t of the state x: the slaves compute the forces
	void                 derivatives(Real t, const std::vector<Real>& x, std::vector<Real>& dxdt);
	std::vector<Body::id_t> moved;  // (the bodies of the state, in order)
	void                 collectBodies();
};

class RungeKuttaCashKarp54Integrator : public Integrator {
public:
	YADE_CLASS_BASE_DOC_ATTRS(RungeKuttaCashKarp54Integrator, Integrator, "RungeKuttaCashKarp54Integrator engine.\n\nIt advances the bodies over each time step :yref:`O.dt<Omega.dt>` with the embedded Runge-Kutta method of Cash and Karp (fifth order, its fourth-order companion giving the error), in substeps whose size it adapts so that the error of every component of the state stays below abs_err + rel_err (a_x \\|x\\| + a_dxdt h \\|dx/dt\\|). A contact law whose forces depend on the history (a shear force built by increments) is evaluated at every stage and accumulates its increments there: the method's order holds for forces that are functions of the state.",
	        ((Real, abs_err, 1e-6, 0, "Absolute integration tolerance"))
	        ((Real, rel_err, 1e-6, 0, "Relative integration tolerance"))
	        ((Real, a_x, 1.0, 0, "Weight of the state's magnitude in the tolerance."))
	        ((Real, a_dxdt, 1.0, 0, "Weight of the derivative's magnitude (times the substep) in the tolerance."))
	        ((Real, stepsize, 1e-6, 0, "It is not important for an adaptive integration but important for the observer for setting the found states after integration (the first trial substep; later substeps start from the last accepted one's proposal)"))
	        ((Real, nextStep, -1, Attr::hidden, "The substep proposed by the last accepted one.")));
	void action() override;
};

class GeneralIntegratorInsertionSortCollider : public InsertionSortCollider {
public:
	YADE_CLASS_BASE_DOC(GeneralIntegratorInsertionSortCollider, InsertionSortCollider, "This class is the adaptive version of the InsertionSortCollider and changes the NewtonIntegrator dependency of the collider algorithms to the Integrator interface which is more general.\n\n(This collider does not depend on NewtonIntegrator: it checks every body's displacement from its bound, whatever moved it; it behaves as :yref:`InsertionSortCollider`.)");
};

}  // namespace yade
