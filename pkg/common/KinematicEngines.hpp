// Kinematic engines (documentation §2.3.4): partial engines that prescribe the motion of their bodies by setting
// velocities, which NewtonIntegrator integrates (the bodies are usually non-dynamic: facets, walls, boxes, or spheres
// with dynamic=False), so that the collider and the contact laws see the motion; and StepDisplacer.
#pragma once

#include "core/Scene.hpp"

namespace yade {

class KinematicEngine : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC(KinematicEngine, PartialEngine, "Abstract engine for applying prescribed displacement.\n\n.. note:: Derived classes should override the ``apply`` with given list of ``ids`` (not ``action`` with :yref:`PartialEngine.ids`), so that they work when combined together; :yref:`velocity<State.vel>` and :yref:`angular velocity<State.angVel>` of all subscribed bodies is reset before the ``apply`` method is called, it should therefore only increment those quantities.");
	// resets the velocities of ids, then apply(ids)
	void action() override;
	// adds this engine's velocities to the bodies of ids (checked to exist)
	virtual void apply(const std::vector<int>& ids) { (void)ids; }
	// the velocities it sets are written to the scene's SphereKinematics as well (keepArrays)
	bool keepsKinematics() const override { return true; }
	// the arrays of the scene's spheres (SphereKinematics), when current, get the new velocities of ids' spheres: the
	// next contact loop then need not gather every body again (positions are unchanged; NewtonIntegrator moves them)
	static void keepArrays(Scene& scene, const std::vector<int>& ids);
	// vel and angVel of ids zero (the start of a step of kinematic engines)
	static void resetVelocities(Scene& scene, const std::vector<int>& ids);
};

class CombinedKinematicEngine : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(CombinedKinematicEngine, PartialEngine, "Engine for applying combined displacements on pre-defined bodies. Constructed using ``+`` operator on regular :yref:`KinematicEngines<KinematicEngine>`. The ``ids`` operated on are those of the first engine in the combination (assigned automatically).",
	        ((std::vector<std::shared_ptr<KinematicEngine>>, comb, , 0, "Kinematic engines that will be combined by this one, run in the order given.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

class TranslationEngine : public KinematicEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(TranslationEngine, KinematicEngine, "Engine applying translation motion (by setting linear velocity) to subscribed bodies.",
	        ((Real, velocity, 0, 0, "Scalar value of the imposed velocity [m/s]. Imposed vector velocity is :yref:`velocity<TranslationEngine.velocity>` * :yref:`translationAxis<TranslationEngine.translationAxis>`"))
	        ((Vector3r, translationAxis, (Vector3r::Zero()), Attr::triggerPostLoad, "Direction of imposed translation [Vector3] (normalized automatically)")));
	void apply(const std::vector<int>& ids) override;
	void postLoad(const std::string& attr) override;
};

class RotationEngine : public KinematicEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(RotationEngine, KinematicEngine, "Engine applying rotation (by setting angular velocity) to subscribed bodies. If :yref:`rotateAroundZero<RotationEngine.rotateAroundZero>` is set, then each body is also displaced around :yref:`zeroPoint<RotationEngine.zeroPoint>`.",
	        ((Real, angularVelocity, 0, 0, "Angular velocity. [rad/s]"))
	        ((Vector3r, rotationAxis, (Vector3r::UnitX()), Attr::triggerPostLoad, "Axis of rotation (direction); will be normalized automatically."))
	        ((bool, rotateAroundZero, false, 0, "If True, bodies will not rotate around their centroids, but rather around ``zeroPoint``."))
	        ((Vector3r, zeroPoint, (Vector3r::Zero()), 0, "Point around which bodies will rotate if ``rotateAroundZero`` is True")));
	void apply(const std::vector<int>& ids) override;
	void postLoad(const std::string& attr) override;
};

class HelixEngine : public RotationEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(HelixEngine, RotationEngine, "Engine applying both rotation and translation, along the same axis, whence the name HelixEngine",
	        ((Real, linearVelocity, 0, 0, "Linear velocity [m/s]"))
	        ((Real, angleTurned, 0, 0, "How much have we turned so far. |yupdate| [rad]")));
	void apply(const std::vector<int>& ids) override;
};

class InterpolatingHelixEngine : public HelixEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(InterpolatingHelixEngine, HelixEngine, "Engine applying spiral motion, finding current angular velocity by linearly interpolating in times and velocities and translation by using slope parameter. \n\n The interpolation assumes the margin value before the first time point and last value after the last time point. If wrap is specified, time will wrap around the last times value to the first one (note that no interpolation between last and first values is done).",
	        ((std::vector<Real>, times, , 0, "List of time points at which velocities are given; must be increasing [s]"))
	        ((std::vector<Real>, angularVelocities, , 0, "List of angular velocities; manadatorily of same length as times. [rad/s]"))
	        ((bool, wrap, false, 0, "Wrap t if t>times_n, i.e. t_wrapped=t-N*(times_n-times_0)"))
	        ((Real, slope, 0, 0, "Axial translation per radian turn (can be negative) [m/rad]")));
	void apply(const std::vector<int>& ids) override;
};

class HarmonicMotionEngine : public KinematicEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(HarmonicMotionEngine, KinematicEngine, "This engine implements the harmonic oscillation of bodies. See also :yref:`HarmonicForceEngine` that applies a harmonic force, see also the dynamics of harmonic motion http://en.wikipedia.org/wiki/Simple_harmonic_motion#Dynamics_of_simple_harmonic_motion\n\nThe displacement from the position at time :math:`t_0` (when the engine first ran) is :math:`A\\cos(\\omega t+\\varphi)-A\\cos(\\omega t_0+\\varphi)` per component, :math:`\\omega=2\\pi f`; the velocity of each step is that displacement's increment over the step divided by the time step, so that the positions follow the formula at every step.",
	        ((Vector3r, A, (Vector3r::Zero()), 0, "Amplitude [m]"))
	        ((Vector3r, f, (Vector3r::Zero()), 0, "Frequency [hertz]"))
	        ((Vector3r, fi, (Vector3r::Constant(math::pi / 2)), 0, "Initial phase [radians]. By default, the body oscillates around initial position.")));
	void apply(const std::vector<int>& ids) override;
};

class HarmonicRotationEngine : public RotationEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(HarmonicRotationEngine, RotationEngine, "This engine implements the harmonic-rotation oscillation of bodies. http://en.wikipedia.org/wiki/Simple_harmonic_motion#Dynamics_of_simple_harmonic_motion ; please, set dynamic=False for bodies, droven by this engine, otherwise amplitude will be 2x more, than awaited.\n\nThe angle turned about :yref:`rotationAxis<RotationEngine.rotationAxis>` is :math:`A\\cos(\\omega t+\\varphi)-A\\cos(\\omega t_0+\\varphi)`, :math:`\\omega=2\\pi f` (as :yref:`HarmonicMotionEngine`).",
	        ((Real, A, 0, 0, "Amplitude [rad]"))
	        ((Real, f, 0, 0, "Frequency [hertz]"))
	        ((Real, fi, math::pi / 2, 0, "Initial phase [radians]. By default, the body oscillates around initial position.")));
	void apply(const std::vector<int>& ids) override;
};

class ServoPIDController : public TranslationEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(ServoPIDController, TranslationEngine, "PIDController servo-engine for applying prescribed force on bodies. http://en.wikipedia.org/wiki/PID_controller\n\nEvery :yref:`iterPeriod<ServoPIDController.iterPeriod>` steps the force that the bodies receive against their motion along :yref:`axis<ServoPIDController.axis>` (minus the component along the axis of the sum of the forces on them) is compared with :yref:`target<ServoPIDController.target>`; the error e (target minus that force) gives the velocity along the axis, kP e + kI Σe + kD (e - e_prev), limited to :yref:`maxVelocity<ServoPIDController.maxVelocity>` in magnitude when that is positive. Place it after the :yref:`InteractionLoop` (which computes the forces) and before :yref:`NewtonIntegrator`.",
	        ((Real, maxVelocity, 0.0, 0, "Velocity [m/s] (the largest magnitude of the applied velocity; 0 or negative: no limit)"))
	        ((Vector3r, axis, (Vector3r::Zero()), 0, "Unit vector along which apply the velocity [-]"))
	        ((Real, target, 0.0, 0, "Target value for the controller [N]"))
	        ((Vector3r, current, (Vector3r::Zero()), 0, "Current value for the controller [N] (the sum of the forces on the bodies, projected on the axis) |yupdate|"))
	        ((Real, kP, 0.0, 0, "Proportional gain/coefficient for the PID-controller [-]"))
	        ((Real, kI, 0.0, 0, "Integral gain/coefficient for the PID-controller [-]"))
	        ((Real, kD, 0.0, 0, "Derivative gain/coefficient for the PID-controller [-]"))
	        ((Real, iTerm, 0.0, 0, "Integral term [N]"))
	        ((Real, curVel, 0.0, 0, "Current applied velocity [m/s]"))
	        ((Real, errorCur, 0.0, 0, "Current error [N]"))
	        ((Real, errorPrev, 0.0, 0, "Previous error [N]"))
	        ((Real, iterPeriod, 100.0, 0, "Periodicity criterion of velocity correlation [-]"))
	        ((Real, iterPrevStart, -1.0, 0, "Previous iteration of velocity correlation [-]")));
	void apply(const std::vector<int>& ids) override;
};

class StepDisplacer : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(StepDisplacer, PartialEngine, "Apply generalized displacement (displacement or rotation) stepwise on subscribed bodies. Could be used for purposes of contact law tests (by moving one sphere compared to another), but in this case, see rather :yref:`LawTester`",
	        ((Vector3r, mov, (Vector3r::Zero()), 0, "Linear displacement step to be applied per iteration, by addition to :yref:`State.pos`."))
	        ((Quaternionr, rot, (Quaternionr::Identity()), 0, "Rotation step to be applied per iteration (via rotation composition with :yref:`State.ori`)."))
	        ((bool, setVelocities, false, 0, "If false, positions and orientations are directly updated, without changing the speeds of concerned bodies. If true, only velocity and angularVelocity are modified. In this second case :yref:`integrator<NewtonIntegrator>` is supposed to be used, so that, thanks to this Engine, the bodies will have the prescribed jump over one iteration (dt).")));
	void action() override;
	// with setVelocities it only sets velocities (and keeps the arrays); otherwise it moves the bodies itself
	bool keepsKinematics() const override { return setVelocities; }
};

}  // namespace yade
