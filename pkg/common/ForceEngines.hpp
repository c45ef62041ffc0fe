// Engines that add forces or torques (documentation §2.3.4 partial engines, §2.3.3 field appliers): they change no
// body's state, so the scene's SphereKinematics stay current (Engine::keepsKinematics).
#pragma once

#include "core/Scene.hpp"
#include "pkg/common/Engines.hpp"

namespace yade {

class ForceEngine : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(ForceEngine, PartialEngine, "Apply contact force on some particles at each step.",
	        ((Vector3r, force, (Vector3r::Zero()), 0, "Force to apply.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

class InterpolatingDirectedForceEngine : public ForceEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(InterpolatingDirectedForceEngine, ForceEngine, "Engine for applying force of varying magnitude but constant direction on subscribed bodies. times and magnitudes must have the same length, direction (normalized automatically) gives the orientation. \n\n As usual with interpolating engines: the first magnitude is used before the first time point, last magnitude is used after the last time point. Wrap specifies whether time wraps around the last time point to the first time point.",
	        ((std::vector<Real>, times, , 0, "Time readings [s]"))
	        ((std::vector<Real>, magnitudes, , 0, "Force magnitudes readings [N]"))
	        ((Vector3r, direction, (Vector3r::UnitX()), 0, "Contact force direction (normalized automatically)"))
	        ((bool, wrap, false, 0, "wrap to the beginning of the sequence if beyond the last time point")));
	void action() override;
};

class TorqueEngine : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(TorqueEngine, PartialEngine, "Apply given torque (momentum) value at every subscribed particle, at every step.",
	        ((Vector3r, moment, (Vector3r::Zero()), 0, "Torque value to be applied.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

class HarmonicForceEngine : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(HarmonicForceEngine, PartialEngine, "This engine adds a harmonic (sinusoidal) force to a set of bodies. It is identical to :yref:`HarmonicMotionEngine` except a force amplitude is prescribed instead of motion, see also the dynamics of harmonic motion http://en.wikipedia.org/wiki/Simple_harmonic_motion#Dynamics_of_simple_harmonic_motion\n\nThe force is :math:`A\\sin(2\\pi f t+\\varphi)` per component.",
	        ((Vector3r, A, (Vector3r::Zero()), 0, "Amplitude [N]"))
	        ((Vector3r, f, (Vector3r::Zero()), 0, "Frequency [hertz]"))
	        ((Vector3r, fi, (Vector3r::Zero()), 0, "Initial phase [radians]. By default, the phase is zero such that the force starts at zero.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

class RadialForceEngine : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(RadialForceEngine, PartialEngine, "Apply force of given magnitude directed away from spatial axis.\n\nA body on the axis gets no force (it has no direction away from it).",
	        ((Vector3r, axisPt, (Vector3r::Zero()), 0, "Point on axis"))
	        ((Vector3r, axisDir, (Vector3r::UnitX()), 0, "Axis direction (normalized automatically)"))
	        ((Real, fNorm, 0, 0, "Applied force magnitude")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

class DragEngine : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(DragEngine, PartialEngine, "Apply `drag force <http://en.wikipedia.org/wiki/Drag_equation>`__ on some particles at each step, decelerating them proportionally to their linear velocities. The applied force reads\n\n.. math:: F_{d}=-\\frac{\\vec{v}}{|\\vec{v}|}\\frac{1}{2}\\rho|\\vec{v}|^2 C_d A\n\nwhere $\\rho$ is the medium density (:yref:`density<DragEngine.Rho>`), $v$ is particle's velocity,  $A$ is particle projected area (disc), $C_d$ is the drag coefficient (0.47 for :yref:`Sphere`), \n\n.. note:: Drag force is only applied to spherical particles, listed in ids.",
	        ((Real, Rho, 1.225, 0, "Density of the medium (fluid or air), by default - the density of the air."))
	        ((Real, Cd, 0.47, 0, "Drag coefficient <http://en.wikipedia.org/wiki/Drag_coefficient>`_.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

class LinearDragEngine : public PartialEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(LinearDragEngine, PartialEngine, "Apply `viscous resistance or linear drag <http://en.wikipedia.org/wiki/Drag_%28physics%29#Very_low_Reynolds_numbers_.E2.80.94_Stokes.27_drag>`__ on some particles at each step, decelerating them proportionally to their linear velocities. The applied force reads\n\n.. math:: F_{d}=-b{\\vec{v}} \n\nwhere $b$ is the linear drag, $\\vec{v}$ is particle's velocity. \n\n.. math:: b=6\\pi\\nu r \n\nwhere $\\nu$ is the medium viscosity, $r$ is the `Stokes radius <http://en.wikipedia.org/wiki/Stokes_radius>`__ of the particle (but in this case we accept it equal to sphere radius for simplification), \n\n.. note:: linear drag is only applied to spherical particles, listed in ids.",
	        ((Real, nu, 0.001, 0, "Viscosity of the medium.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

class AxialGravityEngine : public FieldApplier {
public:
	YADE_CLASS_BASE_DOC_ATTRS(AxialGravityEngine, FieldApplier, "Apply acceleration (independent of distance) directed towards an axis.\n\nA body on the axis gets no force.",
	        ((Vector3r, axisPoint, (Vector3r::Zero()), 0, "Point through which the axis is passing."))
	        ((Vector3r, axisDirection, (Vector3r::UnitX()), 0, "direction of the gravity axis (will be normalized automatically)"))
	        ((Real, acceleration, 0, 0, "Acceleration magnitude [kgms⁻²]"))
	        ((int, mask, 0, 0, "If mask defined, only bodies with corresponding groupMask will be affected by this engine. If 0, all bodies will be affected.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

class CentralConstantAccelerationEngine : public FieldApplier {
public:
	YADE_CLASS_BASE_DOC_ATTRS(CentralConstantAccelerationEngine, FieldApplier, "Engine applying constant acceleration to all bodies, towards a central body. Ignoring the distance between them.\n\nA body at the central body's position gets no force. With :yref:`reciprocal<CentralConstantAccelerationEngine.reciprocal>`, the central body gets the opposite of the sum of the forces on the others (their reactions).",
	        ((Body::id_t, centralBody, Body::ID_NONE, 0, "The :yref:`body<Body>` towards which all other bodies are attracted."))
	        ((Real, accel, 0, 0, "Acceleration magnitude [kgms⁻²]"))
	        ((bool, reciprocal, false, 0, "If true, acceleration will be applied on the central body as well."))
	        ((int, mask, 0, 0, "If mask defined, only bodies with corresponding groupMask will be affected by this engine. If 0, all bodies will be affected.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

}  // namespace yade
