// Boundary controllers of a box of six walls: TriaxialStressController (stress or strain rate per axis, or growth of
// the particles), its deprecated state machines TriaxialCompressionEngine and ThreeDTriaxialEngine, and
// UniaxialStrainer (two groups of bodies pulled apart along an axis). See doc/decisions.md, "Boundary controllers".
#pragma once

#include "core/Scene.hpp"
#include "pkg/common/Recorders.hpp"

#include <array>

namespace yade {

class BoundaryController : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC(BoundaryController, GlobalEngine, "Base for engines controlling boundary conditions of simulations. Not to be used directly.");
};

class TriaxialStressController : public BoundaryController {
public:
	// the internal numbering of the boundaries (stress(id)): the order of the default wall ids, as utils.aabbWalls
	// returns them: 0- 0+ 1- 1+ 2- 2+
	enum { wall_left = 0, wall_right, wall_bottom, wall_top, wall_back, wall_front };
	YADE_CLASS_BASE_DOC_ATTRS(TriaxialStressController, BoundaryController, "An engine maintaining constant stresses or constant strain rates on some boundaries of a parallelipipedic packing. The stress/strain control is defined for each axis using :yref:`TriaxialStressController::stressMask` (a bitMask) and target values are defined by goal1,goal2, and goal3. The sign conventions of continuum mechanics are used for strains and stresses (positive traction).\n\n.. note::\n\tThe algorithms used have been developed initialy for simulations reported in [Chareyre2002a]_ and [Chareyre2005]_. They have been ported to Yade in a second step and used in e.g. [Kozicki2008]_,[Scholtes2009b]_,[Jerier2010b]_.",
	        ((int, stiffnessUpdateInterval, 10, 0, "iteration period for measuring the resultant packing-boundaries stiffnesses, for stress servo-control"))
	        ((int, radiusControlInterval, 10, 0, "iteration period of the particles' growth during internal compaction (:yref:`TriaxialStressController::internalCompaction`)"))
	        ((int, computeStressStrainInterval, 10, 0, "(accepted; stresses, strains and porosity are computed at every step, which costs little: six walls)"))
	        ((Real, stressDamping, 0.25, 0, "wall damping coefficient for the stress control - wallDamping=0 implies a (theoretical) perfect control, wallDamping=1 means no movement"))
	        ((Real, strainDamping, 0.99, 0, "coefficient used for smoother transitions in the strain rate. The rate reaches the target value like $d^n$ reaches 0, where $d$ is the damping coefficient and $n$ is the number of steps"))
	        ((Real, thickness, -1, 0, "thickness of boxes (needed by some functions); negative: each wall's own thickness, twice its :yref:`Box.extents` along its axis (0 for other shapes)"))
	        ((int, wall_bottom_id, 2, 0, "id of boundary ; coordinate 1- (default value is ok if aabbWalls are appended BEFORE spheres.)"))
	        ((int, wall_top_id, 3, 0, "id of boundary ; coordinate 1+ (default value is ok if aabbWalls are appended BEFORE spheres.)"))
	        ((int, wall_left_id, 0, 0, "id of boundary ; coordinate 0- (default value is ok if aabbWalls are appended BEFORE spheres.)"))
	        ((int, wall_right_id, 1, 0, "id of boundary ; coordinate 0+ (default value is ok if aabbWalls are appended BEFORE spheres.)"))
	        ((int, wall_front_id, 5, 0, "id of boundary ; coordinate 2+ (default value is ok if aabbWalls are appended BEFORE spheres.)"))
	        ((int, wall_back_id, 4, 0, "id of boundary ; coordinate 2- (default value is ok if aabbWalls are appended BEFORE spheres.)"))
	        ((bool, wall_bottom_activated, true, 0, "if true, this wall moves according to the target value (stress or strain rate)."))
	        ((bool, wall_top_activated, true, 0, "if true, this wall moves according to the target value (stress or strain rate)."))
	        ((bool, wall_left_activated, true, 0, "if true, this wall moves according to the target value (stress or strain rate)."))
	        ((bool, wall_right_activated, true, 0, "if true, this wall moves according to the target value (stress or strain rate)."))
	        ((bool, wall_front_activated, true, 0, "if true, this wall moves according to the target value (stress or strain rate)."))
	        ((bool, wall_back_activated, true, 0, "if true, this wall moves according to the target value (stress or strain rate)."))
	        ((Real, height, 0, 0, "size of the box (1-axis) |yupdate|"))
	        ((Real, width, 0, 0, "size of the box (0-axis) |yupdate|"))
	        ((Real, depth, 0, 0, "size of the box (2-axis) |yupdate|"))
	        ((Real, height0, 0, 0, "Reference size for strain definition. See :yref:`TriaxialStressController::height`"))
	        ((Real, width0, 0, 0, "Reference size for strain definition. See :yref:`TriaxialStressController::width`"))
	        ((Real, depth0, 0, 0, "Reference size for strain definition. See :yref:`TriaxialStressController::depth`"))
	        ((Real, goal1, 0, 0, "prescribed stress/strain rate on axis 1, as defined by :yref:`TriaxialStressController::stressMask`"))
	        ((Real, goal2, 0, 0, "prescribed stress/strain rate on axis 2, as defined by :yref:`TriaxialStressController::stressMask`"))
	        ((Real, goal3, 0, 0, "prescribed stress/strain rate on axis 3, as defined by :yref:`TriaxialStressController::stressMask`"))
	        ((int, stressMask, 7, 0, "Bitmask determining wether the imposed :yref:`goal<TriaxialStressController::goal1>` values are stresses (0 for none, 7 for all, 1 for direction 1, 5 for directions 1 and 3, etc.) or strain rates"))
	        ((Real, maxMultiplier, 1.001, 0, "max multiplier of diameters during internal compaction (initial fast increase - :yref:`TriaxialStressController::finalMaxMultiplier` is used in a second stage)"))
	        ((Real, finalMaxMultiplier, 1.00001, 0, "max multiplier of diameters during internal compaction (secondary precise adjustment - :yref:`TriaxialStressController::maxMultiplier` is used in the initial stage)"))
	        ((Real, max_vel, 1, 0, "Maximum allowed walls velocity [m/s]. This value superseeds the one assigned by the stress controller if the later is higher. max_vel can be set to infinity in many cases, but sometimes helps stabilizing packings. Based on this value, different maxima are computed for each axis based on the dimensions of the sample, so that if each boundary moves at its maximum velocity, the strain rate will be isotropic (see e.g. :yref:`TriaxialStressController::max_vel1`)."))
	        ((Real, previousStress, 0, 0, "|yupdate|"))
	        ((Real, previousMultiplier, 1, 0, "|yupdate|"))
	        ((bool, internalCompaction, true, 0, "Switch between 'external' (walls) and 'internal' (growth of particles) compaction."))
	        ((Real, meanStress, 0, 0, "Mean stress in the packing. |yupdate|"))
	        ((Real, volumetricStrain, 0, 0, "Volumetric strain (see :yref:`TriaxialStressController::strain`). |yupdate|"))
	        ((Real, externalWork, 0, 0, "Mechanical work associated to the boundary conditions, i.e. $\\int_{\\partial\\Omega} \\mathbf{T} \\cdot \\mathbf{u} ds$ with $\\mathbf{T}$ the surface traction and $\\mathbf{u}$ the displacement at the boundary. |yupdate|"))
	        ((bool, updatePorosity, false, 0, "If true, :yref:`solid volume<TriaxialStressController::particlesVolume>` will be updated once (will automatically reset to false after one calculation step) e.g. for porosity calculation purpose. Can be used when volume of particles changes during the simulation (e.g. when particles are erased or when clumps are created)."))
	        // what the engine keeps between steps (saved, not exposed: the Python properties boxVolume, particlesVolume,
	        // porosity, strain, strainRate, max_vel1..3 and the method stress(id) read them)
	        ((bool, initialized, false, Attr::hidden, "Whether the first step (references, walls made non-dynamic) was done."))
	        ((std::vector<Vector3r>, wallStress, (std::vector<Vector3r>(6, Vector3r::Zero())), Attr::hidden, "Average stress on each boundary (internal numbering)."))
	        ((std::vector<Real>, wallStiffness, (std::vector<Real>(6, Real(0))), Attr::hidden, "Summed normal stiffness of the contacts of each boundary."))
	        ((std::vector<Vector3r>, wallPrevPos, , Attr::hidden, "Positions of the walls at the previous step (external work)."))
	        ((Vector3r, strainVec, (Vector3r::Zero()), Attr::hidden, "Current (logarithmic) strain."))
	        ((Vector3r, strainRateVec, (Vector3r::Zero()), Attr::hidden, "Current strain rate."))
	        ((Vector3r, imposedRate, (Vector3r::Zero()), Attr::hidden, "The strain rate imposed on each strain-controlled axis, approaching its goal (strainDamping)."))
	        ((Vector3r, maxVel, (Vector3r::Zero()), Attr::hidden, "max_vel1..3"))
	        ((Real, boxVol, 0, Attr::hidden, "Volume of the box."))
	        ((Real, particlesVol, 0, Attr::hidden, "Volume of the particles."))
	        ((Real, porosityVal, 1, Attr::hidden, "Porosity."))
	        ((bool, fineGrowth, false, Attr::hidden, "Internal compaction: the mean stress reached its goal once (finalMaxMultiplier from then on).")));
	void action() override;
	// the average stress on boundary `id` (internal numbering, 0...5); IndexError outside
	Vector3r stress(int id) const;
	// Python properties
	Real boxVolume() const { return boxVol; }
	Real particlesVolume() const { return particlesVol; }
	Real porosity() const { return porosityVal; }

protected:
	// one step of the controller; `smoothRates`: the strain-controlled axes' rates approach their goals by
	// strainDamping (false: the goals are used as they are, a derived engine smoothed them itself)
	void controllerStep(bool smoothRates);
	// the six walls' body ids in the internal numbering, checked (clear errors for missing walls)
	std::array<Body::id_t, 6> wallIds() const;
	bool activated(int wall) const;
	Real goal(int axis) const { return axis == 0 ? goal1 : (axis == 1 ? goal2 : goal3); }
	void setGoal(int axis, Real v) { (axis == 0 ? goal1 : (axis == 1 ? goal2 : goal3)) = v; }
	// sizes, stresses, strains, porosity from the walls' positions and forces
	void measure(const std::array<Body::id_t, 6>& ids);
	void updateStiffness(const std::array<Body::id_t, 6>& ids);
	void computeParticlesVolume();
	void controlInternalStress();
	// the per-axis maximum velocity of a stress-controlled wall (derived engines may give their own)
	virtual Real maxWallVelocity(int axis) const { return maxVel[axis]; }
	Real halfThickness(const Body& b, int axis) const;
};

class ThreeDTriaxialEngine : public TriaxialStressController {
public:
	YADE_CLASS_BASE_DOC_ATTRS(ThreeDTriaxialEngine, TriaxialStressController, "The engine perform a triaxial compression with a control in direction 'i' in stress (if stressControl_i) else in strain.\n\nFor a stress control the imposed stress is specified by 'sigma_i' with a 'max_veli' depending on 'strainRatei'. To obtain the same strain rate in stress control than in strain control you need to set 'wallDamping = 0.8'. For a strain control the imposed strain is specified by 'strainRatei'. With this engine you can also perform internal compaction by growing the size of particles by using ``TriaxialStressController::controlInternalStress``. For that, just switch on 'internalCompaction=1' and fix sigma_iso=value of mean pressure that you want at the end of the internal compaction.\n\n.. warning::\n\tThis engine is deprecated, please switch to TriaxialStressController if you expect long term support.",
	        ((Real, strainRate1, 0, 0, "target strain rate in direction 1 (./s, >0 for compression)"))
	        ((Real, currentStrainRate1, 0, 0, "current strain rate in direction 1 - converging to :yref:`ThreeDTriaxialEngine::strainRate1` (./s)"))
	        ((Real, strainRate2, 0, 0, "target strain rate in direction 2 (./s, >0 for compression)"))
	        ((Real, currentStrainRate2, 0, 0, "current strain rate in direction 2 - converging to :yref:`ThreeDTriaxialEngine::strainRate2` (./s)"))
	        ((Real, strainRate3, 0, 0, "target strain rate in direction 3 (./s, >0 for compression)"))
	        ((Real, currentStrainRate3, 0, 0, "current strain rate in direction 3 - converging to :yref:`ThreeDTriaxialEngine::strainRate3` (./s)"))
	        ((Real, UnbalancedForce, 1, 0, "mean resultant forces divided by mean contact force"))
	        ((Real, frictionAngleDegree, -1, 0, "Value of friction used in the simulation if (updateFrictionAngle)"))
	        ((bool, updateFrictionAngle, false, 0, "Switch to activate the update of the intergranular frictionto the value :yref:`ThreeDTriaxialEngine::frictionAngleDegree`."))
	        ((bool, stressControl_1, true, 0, "Switch to choose a stress or a strain control in directions 1"))
	        ((bool, stressControl_2, true, 0, "Switch to choose a stress or a strain control in directions 2"))
	        ((bool, stressControl_3, true, 0, "Switch to choose a stress or a strain control in directions 3"))
	        ((std::string, Key, "", 0, "A string appended at the end of all files, use it to name simulations.")));
	ThreeDTriaxialEngine() { strainDamping = 0.9997; }
	void action() override;
	// assigns a new friction angle (degrees) to the dynamic bodies' FrictMat and their contacts
	void setContactProperties(Real frictionDegree);

protected:
	Real maxWallVelocity(int axis) const override;
};

class TriaxialCompressionEngine : public TriaxialStressController {
public:
	enum { STATE_UNINITIALIZED = 0, STATE_ISO_COMPACTION, STATE_ISO_UNLOADING, STATE_TRIAX_LOADING, STATE_FIXED_POROSITY_COMPACTION, STATE_LIMBO };
	YADE_CLASS_BASE_DOC_ATTRS(TriaxialCompressionEngine, TriaxialStressController, "The engine is a state machine with the following states; transitions my be automatic, see below.\n\n#. STATE_ISO_COMPACTION: isotropic compaction (compression) until the prescribed mean pressue sigmaIsoCompaction is reached and the packing is stable. The compaction happens either by straining the walls (!internalCompaction) or by growing size of grains (internalCompaction).\n#. STATE_ISO_UNLOADING: isotropic unloading from the previously reached state, until the mean pressure sigmaLateralConfinement is reached (and stabilizes).\n\n\t.. note::\n\t\tthis state will be skipped if sigmaLateralConfinement == sigmaIsoCompaction.\n#. STATE_TRIAX_LOADING: confined uniaxial compression: constant sigmaLateralConfinement is kept at lateral walls (left, right, front, back), while top and bottom walls load the packing in their axis (by straining), until the value of epsilonMax (deformation along the loading axis) is reached. At this point, the simulation is stopped.\n#. STATE_FIXED_POROSITY_COMPACTION: isotropic compaction (compression) until a chosen porosity value (parameter:fixedPorosity). The six walls move with a chosen translation speed (parameter StrainRate).\n#. STATE_TRIAX_LIMBO: currently unused, since simulation is hard-stopped in the previous state.\n\nTransition from COMPACTION to UNLOADING is done automatically if autoUnload==true;\n\nTransition from (UNLOADING to LOADING) or from (COMPACTION to LOADING: if UNLOADING is skipped) is done automatically if autoCompressionActivation=true; Both autoUnload and autoCompressionActivation are true by default.\n\n.. note::\n\tMost of the algorithms used have been developed initialy for simulations reported in [Chareyre2002a]_ and [Chareyre2005]_. They have been ported to Yade in a second step and used in e.g. [Kozicki2008]_,[Scholtes2009b]_,[Jerier2010b]_.\n\n.. warning::\n\tThis engine is deprecated, please switch to TriaxialStressController if you expect long term support.",
	        ((Real, strainRate, 0, 0, "target strain rate (./s, >0 for compression)"))
	        ((Real, currentStrainRate, 0, 0, "current strain rate - converging to :yref:`TriaxialCompressionEngine::strainRate` (./s)"))
	        ((Real, UnbalancedForce, 1, 0, "mean resultant forces divided by mean contact force"))
	        ((Real, StabilityCriterion, 0.001, 0, "tolerance in terms of :yref:`TriaxialCompressionEngine::UnbalancedForce` to consider the packing is stable"))
	        ((Vector3r, translationAxis, (Vector3r::UnitY()), 0, "compression axis"))
	        ((bool, autoCompressionActivation, true, 0, "Auto-switch from isotropic compaction (or unloading state if sigmaLateralConfinement<sigmaIsoCompaction) to deviatoric loading"))
	        ((bool, autoUnload, true, 0, "Auto-switch from isotropic compaction to unloading"))
	        ((bool, autoStopSimulation, false, 0, "Stop the simulation when the sample reach STATE_LIMBO, or keep running"))
	        ((int, testEquilibriumInterval, 20, 0, "interval of checks for transition between phases, higher than 1 saves computation time."))
	        ((int, currentState, STATE_ISO_COMPACTION, 0, "There are 5 possible states in which TriaxialCompressionEngine can be. See above :yref:`yade.wrapper.TriaxialCompressionEngine`"))
	        ((int, previousState, STATE_ISO_COMPACTION, 0, "Previous state (used to detect manual changes of the state in .xml)"))
	        ((Real, sigmaIsoCompaction, 1, 0, "Prescribed isotropic pressure during the compaction phase (< 0 for real - compressive - compaction)"))
	        ((Real, previousSigmaIso, 1, 0, "Previous value of inherited sigma_iso (used to detect manual changes of the confining pressure)"))
	        ((Real, sigmaLateralConfinement, 1, 0, "Prescribed confining pressure in the deviatoric loading (< 0 for classical compressive cases); might be different from :yref:`TriaxialCompressionEngine::sigmaIsoCompaction`"))
	        ((std::string, Key, "", 0, "A string appended at the end of all files, use it to name simulations."))
	        ((bool, noFiles, false, 0, "If true, no files will be generated (*.xml, *.spheres,...)"))
	        ((Real, frictionAngleDegree, -1, 0, "Value of friction assigned just before the deviatoric loading"))
	        ((Real, epsilonMax, 0.5, 0, "Value of axial deformation for which the loading must stop"))
	        ((Real, uniaxialEpsilonCurr, 1, 0, "Current value of axial deformation during confined loading (is reference to strain[1])"))
	        ((Real, maxStress, 0, 0, "Max absolute value of axial stress during the simulation (for post-processing)"))
	        ((Real, sigma_iso, 0, 0, "prescribed confining stress (see :yref:'TriaxialCompressionEngine::isAxisymetric')"))
	        ((bool, isAxisymmetric, false, 0, "if true, sigma_iso is assigned to sigma1, 2 and 3 (applies at each iteration and overrides user-set values of s1,2,3)"))
	        ((bool, fixedPoroCompaction, false, 0, "A special type of compaction with imposed final porosity :yref:`TriaxialCompressionEngine::fixedPorosity` (WARNING : can give unrealistic results!)"))
	        ((Real, fixedPorosity, 0, 0, "Value of porosity chosen by the user"))
	        ((int, warn, 0, 0, "counter used for sending a deprecation warning once"))
	        ((bool, stateEntered, false, Attr::hidden, "Whether the entry actions of currentState were done.")));
	void action() override;
	void setContactProperties(Real frictionDegree);

private:
	void enterState(int state);
	int  loadingAxis() const;
};

class UniaxialStrainer : public BoundaryController {
public:
	YADE_CLASS_BASE_DOC_ATTRS(UniaxialStrainer, BoundaryController, "Axial displacing two groups of bodies in the opposite direction with given strain rate.",
	        ((Real, strainRate, math::NaN(), 0, "Rate of strain, starting at 0, linearly raising to strainRate. [-]"))
	        ((Real, absSpeed, math::NaN(), 0, "alternatively, absolute speed of boundary motion can be specified; this is effective only at the beginning and if strainRate is not set; changing absSpeed directly during simulation wil have no effect. [ms⁻¹]"))
	        ((Real, initAccelTime, -200, 0, "Time for strain reaching the requested value (linear interpolation). If negative, the time is dt*(-initAccelTime), where dt is the timestep at the first iteration. [s]"))
	        ((Real, stopStrain, math::NaN(), 0, "Strain at which we will pause simulation; inactive (nan) by default; must be reached from below (in absolute value)"))
	        ((int, axis, 2, 0, "The axis which is strained (0,1,2 for x,y,z)"))
	        ((int, asymmetry, 0, 0, "If 0, straining is symmetric for negIds and posIds; for 1 (or -1), only posIds are strained and negIds don't move (or vice versa)"))
	        ((std::vector<int>, posIds, , 0, "Bodies on which strain will be applied (on the positive end along the axis)"))
	        ((std::vector<int>, negIds, , 0, "Bodies on which strain will be applied (on the negative end along the axis)"))
	        ((Real, originalLength, math::NaN(), 0, "Distance of reference bodies in the direction of axis before straining started (computed automatically) [m]"))
	        ((Real, limitStrain, 0, 0, "Invert the sense of straining (sharply, without transition) one this value of strain is reached. Not effective if 0."))
	        ((bool, notYetReversed, true, 0, "Flag whether the sense of straining has already been reversed (only used internally)."))
	        ((Real, crossSectionArea, math::NaN(), 0, "crossSection perpendicular to he strained axis; must be given explicitly [m²]"))
	        ((Real, strain, 0, 0, "Current strain value, elongation/originalLength |yupdate| [-]"))
	        ((Real, avgStress, 0, 0, "Current average stress |yupdate| [Pa]"))
	        ((bool, blockDisplacements, false, 0, "Whether displacement of boundary bodies perpendicular to the strained axis are blocked or are free"))
	        ((bool, blockRotations, false, 0, "Whether rotations of boundary bodies are blocked."))
	        ((bool, setSpeeds, false, 0, "should we set speeds at the beginning directly, instead of increasing strain rate progressively?"))
	        ((int, stressUpdateInterval, 10, 0, "How often to recompute stress on supports."))
	        ((Real, currentStrainRate, math::NaN(), 0, "Current strain rate (update automatically). |yupdate|"))
	        ((int, idleIterations, 0, 0, "Number of iterations that will pass without straining activity after stopStrain has been reached"))
	        ((bool, active, true, 0, "Whether this engine is activated"))
	        ((bool, needsInit, true, Attr::hidden, "The first step's set-up is still to be done."))
	        ((Real, accelTime, 0, Attr::hidden, "initAccelTime in seconds (fixed at the first step)."))
	        ((Real, startTime, 0, Attr::hidden, "Time of the first step."))
	        ((int, idleDone, -1, Attr::hidden, "Steps idle since stopStrain was reached (-1: not reached).")));
	void action() override;
};

class TriaxialStateRecorder : public Recorder {
public:
	YADE_CLASS_BASE_DOC_ATTRS(TriaxialStateRecorder, Recorder, "Engine recording triaxial variables (see the variables list in the first line of the output file). This recorder needs :yref:`TriaxialCompressionEngine` or :yref:`ThreeDTriaxialEngine` present in the simulation.",
	        ((Real, porosity, 1, 0, "porosity of the packing [-]")));
	void action() override;
};

}  // namespace yade
