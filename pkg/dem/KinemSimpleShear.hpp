// The simple shear box (SimpleShear's six boxes): KinemSimpleShearBox moves its upper plate and turns the two lateral
// plates so that they keep joining the lower and the upper one; the derived engines choose the upper plate's motion:
// constant normal displacement (KinemCNDEngine), load (KinemCNLEngine), stiffness (KinemCNSEngine), or a vertical
// compression at constant tangential displacement (KinemCTDEngine). See doc/decisions.md, "Boundary controllers".
#pragma once

#include "pkg/dem/Triaxial.hpp"

namespace yade {

#define YADE_KINEM_COMMON_ATTRS                                                                                                             \
	((int, id_boxbas, 1, 0, "the id of the lower wall"))((int, id_topbox, 3, 0, "the id of the upper wall"))                           \
	        ((int, id_boxleft, 0, 0, "the id of the left wall"))((int, id_boxright, 2, 0, "the id of the right wall"))                 \
	        ((int, id_boxfront, 5, 0, "the id of the wall in front of the sample"))((int, id_boxback, 4, 0, "the id of the wall at the back of the sample"))

class KinemSimpleShearBox : public BoundaryController {
public:
	YADE_CLASS_BASE_DOC_ATTRS(KinemSimpleShearBox, BoundaryController, "This class is supposed to be a mother class for all Engines performing loadings on the simple shear box of :yref:`SimpleShear`. It is not intended to be used by itself, but its declaration and implentation will thus contain all what is useful for all these Engines. The script simpleShear.py illustrates the use of the various corresponding Engines.",
	        YADE_KINEM_COMMON_ATTRS
	        ((Real, max_vel, 1.0, 0, "to limit the speed of the vertical displacements done to control σ (CNL or CNS cases) [m/s]"))
	        ((Real, wallDamping, 0.2, 0, "the vertical displacements done to to control σ (CNL or CNS cases) are in fact damped, through this wallDamping"))
	        ((Real, alpha, (math::pi / 2.0), 0, "the angle from the lower box to the left box (trigo wise). Measured by this Engine. Has to be saved, but not to be changed by the user."))
	        ((Real, f0, 0.0, 0, "the (vertical) force acting on the upper plate on the very first time step (determined by the Engine). Controls of the loadings in case of :yref:`KinemCNSEngine` or :yref:`KinemCNLEngine` will be done according to this initial value [N]. Has to be saved, but not to be changed by the user."))
	        ((Real, y0, 0.0, 0, "the height of the upper plate at the very first time step : the engine finds its value [m]. Has to be saved, but not to be changed by the user."))
	        ((bool, firstRun, true, 0, "boolean set to false as soon as the engine has done its job one time : useful to know if initial height of, and normal force sustained by, the upper box are known or not (and thus if they have to be initialized). Has to be saved, but not to be changed by the user."))
	        ((std::vector<int>, temoin_save, , 0, "vector (same length as 'gamma_save' for ex), with 0 or 1 depending whether the save for the corresponding value of gamma has been done (1) or not (0). Has to be saved, but not to be changed by the user."))
	        ((std::string, Key, "", 0, "string to add at the names of the saved files"))
	        ((bool, LOG, false, 0, "boolean controling the output of messages on the screen"))
	        ((Real, topX0, 0, Attr::hidden, "Abscissa of the upper plate at the first step."))
	        ((Vector3r, pivotLeft, (Vector3r::Zero()), Attr::hidden, "Lower end of the left plate's inner face (fixed)."))
	        ((Vector3r, pivotRight, (Vector3r::Zero()), Attr::hidden, "Lower end of the right plate's inner face (fixed).")));
	void action() override;

protected:
	// the six boxes, checked (IndexError/ValueError naming the attribute)
	void checkBoxes() const;
	// first step: references (y0, f0, the plates' pivots)
	void init();
	// moves the upper plate at (vx, vy) during this step, the lateral plates following; the lower, front and back
	// plates stand still
	void letMove(Real vx, Real vy);
	// the plates' geometry now
	Real topInnerY() const;
	Real bottomInnerY() const;
	Real plateArea() const;   // the upper plate's area in contact (length × width of the sample)
	Real topForce() const;    // the vertical force of the sample on the upper plate (> 0 in compression)
	Real topStiffness() const;
	// the vertical velocity of the upper plate that brings its force to `target` (CNL, CNS)
	Real controlledVerticalVelocity(Real target) const;
	void saveState(const std::string& what);
	const Body& box(int id) const { return *(*scene->bodies)[id]; }
	State&      state(int id) { return *(*scene->bodies)[id]->state; }
};

class KinemCTDEngine : public KinemSimpleShearBox {
public:
	YADE_CLASS_BASE_DOC_ATTRS(KinemCTDEngine, KinemSimpleShearBox, "To compress a simple shear sample by moving the upper box in a vertical way only, so that the tangential displacement (defined by the horizontal gap between the upper and lower boxes) remains constant (thus, the CTD = Constant Tangential Displacement). The lateral boxes move also to keep always contact. All that until this box is submitted to a given stress (:yref:`targetSigma<KinemCTDEngine::targetSigma>`). Moreover saves are executed at each value of stresses stored in the vector :yref:`sigma_save<KinemCTDEngine::sigma_save>`, and at :yref:`targetSigma<KinemCTDEngine::targetSigma>`",
	        ((Real, compSpeed, 0.0, 0, "(vertical) speed of the upper box : >0 for real compression, <0 for unloading [m/s]"))
	        ((std::vector<Real>, sigma_save, , 0, "vector with the values of sigma at which a save of the simulation should be performed [kPa]"))
	        ((Real, targetSigma, 0.0, 0, "the value of sigma at which the compression should stop [kPa]")));
	void action() override;
};

class KinemCNDEngine : public KinemSimpleShearBox {
public:
	YADE_CLASS_BASE_DOC_ATTRS(KinemCNDEngine, KinemSimpleShearBox, "To apply a Constant Normal Displacement (CND) shear for a parallelogram box\n\nThis engine, designed for simulations implying a simple shear box (:yref:`SimpleShear` Preprocessor or scripts/simpleShear.py), allows one to perform a constant normal displacement shear, by translating horizontally the upper plate, while the lateral ones rotate so that they always keep contact with the lower and upper walls.",
	        ((Real, shearSpeed, 0.0, 0, "the speed at which the shear is performed : speed of the upper plate [m/s]"))
	        ((Real, gamma, 0.0, 0, "the current value of the tangential displacement"))
	        ((Real, gammalim, 0.0, 0, "the value of the tangential displacement at wich the displacement is stopped [m]"))
	        ((std::vector<Real>, gamma_save, , 0, "vector with the values of gamma at which a save of the simulation is performed [m]")));
	void action() override;
};

class KinemCNLEngine : public KinemSimpleShearBox {
public:
	YADE_CLASS_BASE_DOC_ATTRS(KinemCNLEngine, KinemSimpleShearBox, "To apply a constant normal stress shear (i.e. Constant Normal Load : CNL) for a parallelogram box (simple shear box : :yref:`SimpleShear` Preprocessor or scripts/simpleShear.py)\n\nThis engine allows one to translate horizontally the upper plate while the lateral ones rotate so that they always keep contact with the lower and upper walls.\n\nIn fact the upper plate can move not only horizontally but also vertically, so that the normal stress acting on it remains constant (this constant value is not chosen by the user but is the one that exists at the beginning of the simulation)\n\nThe right vertical displacements which will be allowed are computed from the rigidity Kn of the sample over the wall (so to cancel a deltaSigma, a normal dplt deltaSigma*S/(Kn) is set)\n\nThe movement is moreover controlled by the user via a :yref:`shearSpeed<KinemCNLEngine::shearSpeed>` which will be the speed of the upper wall, and by a maximum value of horizontal displacement :yref:`gammalim<KinemCNLEngine::gammalim>`, after which the shear stops.\n\n.. note::\n\tNot only the positions of walls are updated but also their speeds, which is all but useless considering the fact that in the contact laws these velocities of bodies are used to compute values of tangential relative displacements.\n\n.. warning::\n\tBecause of this last point, if you want to use later saves of simulations executed with this Engine, but without that stopMovement was executed, your boxes will keep their speeds => you will have to cancel them 'by hand' in the .xml.",
	        ((Real, shearSpeed, 0.0, 0, "the speed at wich the shearing is performed : speed of the upper plate [m/s]"))
	        ((Real, gamma, 0.0, 0, "current value of tangential displacement [m]"))
	        ((Real, gammalim, 0.0, 0, "the value of tangential displacement (of upper plate) at wich the shearing is stopped [m]"))
	        ((std::vector<Real>, gamma_save, , 0, "vector with the values of gamma at which a save of the simulation is performed [m]")));
	void action() override;
};

class KinemCNSEngine : public KinemSimpleShearBox {
public:
	YADE_CLASS_BASE_DOC_ATTRS(KinemCNSEngine, KinemSimpleShearBox, "To apply a Constant Normal Stifness (CNS) shear for a parallelogram box (simple shear)\n\nThis engine, useable in simulations implying one deformable parallelepipedic box, allows one to translate horizontally the upper plate while the lateral ones rotate so that they always keep contact with the lower and upper walls. The upper plate can move not only horizontally but also vertically, so that the normal rigidity defined by DeltaF(upper plate)/DeltaU(upper plate) = constant (= :yref:`KnC<KinemCNSEngine::KnC>` defined by the user).\n\nThe movement is moreover controlled by the user via a :yref:`shearSpeed<KinemCNSEngine::shearSpeed>` which is the horizontal speed of the upper wall, and by a maximum value of horizontal displacement :yref:`gammalim<KinemCNSEngine::gammalim>` (of the upper plate), after which the shear stops.\n\n.. note::\n\tnot only the positions of walls are updated but also their speeds, which is all but useless considering the fact that in the contact laws these velocities of bodies are used to compute values of tangential relative displacements.\n\n.. warning::\n\tBut, because of this last point, if you want to use later saves of simulations executed with this Engine, but without that stopMovement was executed, your boxes will keep their speeds => you will have to cancel them by hand in the .xml",
	        ((Real, shearSpeed, 0.0, 0, "the speed at wich the shearing is performed : speed of the upper plate [m/s]"))
	        ((Real, gamma, 0.0, 0, "current value of tangential displacement [m]"))
	        ((Real, gammalim, 0.0, 0, "the value of tangential displacement (of upper plate) at wich the shearing is stopped [m]"))
	        ((Real, KnC, 10.0e6, 0, "the normal rigidity chosen by the user [MPa/mm] - the conversion in Pa/m will be made")));
	void action() override;
};

}  // namespace yade
