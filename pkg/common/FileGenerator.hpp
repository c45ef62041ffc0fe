// Scene generators (preprocessors): FileGenerator and the documented generators' parameters. The scenes are built by
// the Python layer (yade._preprocessors: FileGenerator.generate and load), from these attributes.
#pragma once

#include "core/Serializable.hpp"

namespace yade {

class FileGenerator : public Serializable {
public:
	YADE_CLASS_BASE_DOC(FileGenerator, Serializable, "Base class for scene generators, preprocessors.");
};

class TriaxialTest : public FileGenerator {
public:
	YADE_CLASS_BASE_DOC_ATTRS(TriaxialTest, FileGenerator, "Create a scene for triaxal test.\n\n**Introduction** Yade includes tools to simulate triaxial tests on particles assemblies. This preprocessor (and variants like e.g. :yref:`CapillaryTriaxialTest`) illustrate how to use them. It generates a scene which will - by default - go through the following steps :\n\n* generate random loose packings in a parallelepiped.\n* compress the packing isotropicaly, either squeezing the packing between moving rigid boxes or expanding the particles while boxes are fixed (depending on flag :yref:`internalCompaction<TriaxialTest::internalCompaction>`). The confining pressure in this stage is defined via :yref:`sigmaIsoCompaction<TriaxialTest::sigmaIsoCompaction>`.\n* when the packing is dense and stable, simulate a loading path and get the mechanical response as a result.\n\nThe default loading path corresponds to a constant lateral stress (:yref:`sigmaLateralConfinement<TriaxialTest::sigmaLateralConfinement>`) in 2 directions and constant strain rate on the third direction. This default loading path is performed when the flag :yref:`autoCompressionActivation<TriaxialTest::autoCompressionActivation>` it ``True``, otherwise the simulation stops after isotropic compression.\n\nDifferent loading paths might be performed. In order to define them, the user can modify the flags found in engine :yref:`TriaxialStressController` at any point in the simulation (in c++). If ``TriaxialStressController.wall_X_activated`` is ``true`` boundary X is moved automatically to maintain the defined stress level *sigmaN* (see axis conventions below). If ``false`` the boundary is not controlled by the engine at all. In that case the user is free to prescribe fixed position, constant velocity, or more complex conditions.\n\n.. note:: *Axis conventions.* Boundaries perpendicular to the *x* axis are called \"left\" and \"right\", *y* corresponds to \"top\" and \"bottom\", and axis *z* to \"front\" and \"back\". In the default loading path, strain rate is assigned along *y*, and constant stresses are assigned on *x* and *z*.\n\n**Essential engines**\n\n#. The :yref:`TriaxialCompressionEngine` is used for controlling the state of the sample and simulating loading paths. :yref:`TriaxialCompressionEngine` inherits from :yref:`TriaxialStressController`, which computes stress- and strain-like quantities in the packing and maintain a constant level of stress at each boundary. :yref:`TriaxialCompressionEngine` has few more members in order to impose constant strain rate and control the transition between isotropic compression and triaxial test. Transitions are defined by changing some flags of the :yref:`TriaxialStressController`, switching from/to imposed strain rate to/from imposed stress.\n#. The class :yref:`TriaxialStateRecorder` is used to write to a file the history of stresses and strains.\n#. :yref:`TriaxialTest` is using :yref:`GlobalStiffnessTimeStepper` to compute an appropriate $\\Dt$ for the numerical scheme.\n\n.. note:: ``TriaxialStressController::ComputeUnbalancedForce`` returns a value that can be useful for evaluating the stability of the packing. It is defined as (mean force on particles)/(mean contact force), so that it tends to 0 in a stable packing. This parameter is checked by :yref:`TriaxialCompressionEngine` to switch from one stage of the simulation to the next one (e.g. stop isotropic confinement and start axial loading)",
	        ((std::string, importFilename, "", 0, "File with positions and sizes of spheres."))
	        ((std::string, Key, "", 0, "A code that is added to output filenames."))
	        ((std::string, WallStressRecordFile, "./WallStresses", 0, "File the TriaxialStateRecorder writes to (with :yref:`Key<TriaxialTest::Key>` appended)"))
	        ((Vector3r, lowerCorner, (Vector3r::Zero()), 0, "Lower corner of the box."))
	        ((Vector3r, upperCorner, (Vector3r(1, 1, 1)), 0, "Upper corner of the box."))
	        ((int, numberOfGrains, 400, 0, "Number of generated spheres."))
	        ((Real, radiusMean, -1, 0, "Mean radius. If negative (default), autocomputed to as a function of box size and :yref:`TriaxialTest::numberOfGrains`"))
	        ((Real, radiusStdDev, 0.3, 0, "Normalized standard deviation of generated sizes."))
	        ((std::string, fixedBoxDims, "", 0, "string that contains some subset (max. 2) of {'x','y','z'} ; contains axes will have box dimension hardcoded, even if box is scaled as mean_radius is prescribed: scaling will be applied on the rest."))
	        ((int, seed, 0, 0, "Seed used for the call to makeCloud"))
	        ((Real, thickness, 0.001, 0, "thickness of boundaries. It is arbitrary and should have no effect"))
	        ((Real, wallOversizeFactor, 1.3, 0, "Make boundaries larger than the packing to make sure spheres don't go out during deformation."))
	        ((bool, facetWalls, false, 0, "Use facets for boundaries (not tested)"))
	        ((bool, wallWalls, false, 0, "Use walls for boundaries (not tested)"))
	        ((Real, density, 2600, 0, "density of spheres"))
	        ((Real, sphereYoungModulus, 15000000.0, 0, "Stiffness of spheres."))
	        ((Real, sphereKsDivKn, 0.5, 0, "Ratio of shear vs. normal contact stiffness for spheres."))
	        ((Real, sphereFrictionDeg, 18.0, 0, "Friction angle [°] of spheres assigned just before triaxial testing."))
	        ((Real, compactionFrictionDeg, 18.0, 0, "Friction angle [°] of spheres during compaction (different values result in different porosities)]. This value is overridden by :yref:`TriaxialTest::sphereFrictionDeg` before triaxial testing."))
	        ((Real, boxYoungModulus, 15000000.0, 0, "Stiffness of boxes."))
	        ((Real, boxKsDivKn, 0.5, 0, "Ratio of shear vs. normal contact stiffness for boxes."))
	        ((Real, boxFrictionDeg, 0.0, 0, "Friction angle [°] of boundaries contacts."))
	        ((Real, dampingForce, 0.2, 0, "Coefficient of Cundal-Non-Viscous damping (applied on on the 3 components of forces)"))
	        ((Real, dampingMomentum, 0.2, 0, "Coefficient of Cundal-Non-Viscous damping (applied on on the 3 components of torques)"))
	        ((Real, defaultDt, -1, 0, "Max time-step. Used as initial value if defined. Latter adjusted by the time stepper."))
	        ((int, timeStepUpdateInterval, 50, 0, "interval for :yref:`GlobalStiffnessTimeStepper`"))
	        ((bool, internalCompaction, false, 0, "flag for choosing between moving boundaries or increasing particles sizes during the compaction stage."))
	        ((Real, maxMultiplier, 1.01, 0, "max multiplier of diameters during internal compaction (initial fast increase)"))
	        ((Real, finalMaxMultiplier, 1.001, 0, "max multiplier of diameters during internal compaction (secondary precise adjustment)"))
	        ((int, radiusControlInterval, 10, 0, "interval between size changes when growing spheres."))
	        ((Real, maxWallVelocity, 10, 0, "max velocity of boundaries. Usually useless, but can help stabilizing the system in some cases."))
	        ((int, wallStiffnessUpdateInterval, 10, 0, "interval for updating the stiffness of sample/boundaries contacts"))
	        ((Real, sigmaIsoCompaction, -50000, 0, "Confining stress during isotropic compaction (< 0 for real - compressive - compaction)."))
	        ((Real, sigmaLateralConfinement, -50000, 0, "Lateral stress during triaxial loading (< 0 for classical compressive cases). An isotropic unloading is performed if the value is not equal to :yref:`TriaxialTest::sigmaIsoCompaction`."))
	        ((Real, strainRate, 0.1, 0, "Strain rate in triaxial loading."))
	        ((Real, StabilityCriterion, 0.01, 0, "Value of unbalanced force for which the system is considered stable. Used in conditionals to switch between loading stages."))
	        ((bool, autoCompressionActivation, true, 0, "Do we just want to generate a stable packing under isotropic pressure (false) or do we want the triaxial loading to start automatically right after compaction stage (true)?"))
	        ((bool, autoUnload, true, 0, "auto adjust the isotropic stress state from :yref:`TriaxialTest::sigmaIsoCompaction` to :yref:`TriaxialTest::sigmaLateralConfinement` if they have different values. See docs for :yref:`TriaxialCompressionEngine::autoUnload`"))
	        ((bool, autoStopSimulation, false, 0, "freeze the simulation when conditions are reached (don't activate this if you want to be able to run/stop from Qt GUI)"))
	        ((bool, noFiles, false, 0, "Do not create any files during run (.xml, .spheres, wall stress records)"))
	        ((int, recordIntervalIter, 20, 0, "interval between file outputs")));
};

class SimpleShear : public FileGenerator {
public:
	YADE_CLASS_BASE_DOC_ATTRS(SimpleShear, FileGenerator, "Preprocessor for a simple shear box model. The packing initially conforms a gas-like, very loose, state (see utils.makeCloud function), but importing some existing packing from a text file can be also performed after little change in the source code. In its current state, the preprocessor carries out an oedometric compression, until a value of normal stress equal to 2 MPa (and a stable mechanical state). Others Engines such as :yref:`KinemCNDEngine`, :yref:`KinemCNSEngine` and :yref:`KinemCNLEngine`, could be used to apply resp. constant normal displacement, constant normal rigidity and constant normal stress paths using such a simple shear box.",
	        ((Real, length, 0.1, 0, "initial length (along x-axis) of the shear box [m]"))
	        ((Real, height, 0.02, 0, "initial height (along y-axis) of the shear box [m]"))
	        ((Real, width, 0.04, 0, "initial width (along z-axis) of the shear box [m]"))
	        ((Real, thickness, 0.001, 0, "thickness of the boxes constituting the shear box [m]"))
	        ((Real, density, 2600, 0, "density of the spheres [kg/m³]"))
	        ((Real, matYoungModulus, 4.0e9, 0, "value of :yref:`FrictMat.young` for the bodies [Pa]"))
	        ((Real, matPoissonRatio, 0.04, 0, "value of :yref:`FrictMat.poisson` for the bodies [-]"))
	        ((Real, matFrictionDeg, 37, 0, "value of :yref:`FrictMat.frictionAngle` within the packing and for the two horizontal boundaries (friction is zero along other boundaries) [°] (the necessary conversion in [rad] is done automatically)"))
	        ((bool, gravApplied, false, 0, "depending on this, :yref:`GravityEngine` is added or not to the scene to take into account the weight of particles"))
	        ((Vector3r, gravity, (Vector3r(0, -9.81, 0)), 0, "vector corresponding to used gravity (if :yref:`gravApplied<SimpleShear::gravApplied>`) [m/s²]"))
	        ((int, timeStepUpdateInterval, 50, 0, "value of :yref:`TimeStepper::timeStepUpdateInterval` for the :yref:`TimeStepper` used here")));
};

}  // namespace yade
