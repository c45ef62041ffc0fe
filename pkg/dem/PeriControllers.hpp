// Boundary controllers of the periodic cell: PeriTriaxController (stress or strain along each axis, by the cell's
// velocity gradient), PeriIsoCompressor (a series of isotropic stresses). They set the diagonal of Cell.nextVelGrad
// (Cell::setVelGrad) and read the cell's hSize and the Love-Weber stress of the interactions. See doc/decisions.md,
// "Periodic stress and controllers".
#pragma once

#include "core/Scene.hpp"

// BoundaryController is the base of the aperiodic controllers too (pkg/dem/Triaxial.hpp, when it is there)
#if __has_include("pkg/dem/Triaxial.hpp")
#include "pkg/dem/Triaxial.hpp"
#define YADE_PERI_OWN_BOUNDARYCONTROLLER 0
#else
#define YADE_PERI_OWN_BOUNDARYCONTROLLER 1
namespace yade {
class BoundaryController : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC(BoundaryController, GlobalEngine, "Base for engines controlling boundary conditions of simulations. Not to be used directly.");
};
}  // namespace yade
#endif

namespace yade {

namespace peri {
	// the Love-Weber stress σ = 1/V Σ f lᵀ of the real interactions with a NormShearPhys (f on #2, l = x₁ − x₂ −
	// hSize·cellDist, V the cell's volume), and the stiffness of each axis, 1/V Σ (kn nₖ² + ks (1 − nₖ²)) lₖ²
	// (dσₖₖ/dεₖₖ of an affine strain of the contacts); runtime_error for an aperiodic scene (naming `who`)
	void stressAndStiffness(Scene& scene, Matrix3r& stress, Vector3r& stiff, const char* who);
	// the largest extent of the bodies' bounds along each axis (finite ones)
	Vector3r maxBoundSpan(Scene& scene);
	// runs a Python command (a doneHook) in __main__; nothing for an empty one
	void runHook(const std::string& cmd, const char* who);
}

class PeriTriaxController : public BoundaryController {
public:
	YADE_CLASS_BASE_DOC_ATTRS(PeriTriaxController, BoundaryController, "Engine for independently controlling stress or strain in periodic simulations.\n\n:yref:`PeriTriaxController.goal` contains absolute values for the controlled quantity, and :yref:`PeriTriaxController.stressMask` determines meaning of those values (0 for strain, 1 for stress): e.g. ``( 1<<0 | 1<<2 ) = 1 | 4 = 5`` means that ``goal[0]`` and ``goal[2]`` are stress values, and ``goal[1]`` is strain.\n\nSee scripts/test/periodic-triax.py for a simple example.",
	        ((bool, dynCell, false, 0, "Imposed stress can be controlled using the packing stiffness or by applying the laws of dynamic (dynCell=true). Don't forget to assign a :yref:`mass<PeriTriaxController.mass>` to the cell."))
	        ((Vector3r, goal, (Vector3r::Zero()), 0, "Desired stress or strain values (depending on stressMask), strains defined as ``strain(i)=log(Fii)``.\n\n.. warning:: Strains are relative to the :yref:`O.cell.refSize<Cell.refSize>` (reference cell size), not the current one (e.g. at the moment when the new strain value is set)."))
	        ((int, stressMask, 0, 0, "mask determining strain/stress (0/1) meaning for goal components"))
	        ((Vector3r, maxStrainRate, (Vector3r(1, 1, 1)), 0, "Maximum strain rate of the periodic cell."))
	        ((Real, maxUnbalanced, 1e-4, 0, "maximum unbalanced force."))
	        ((Real, absStressTol, 1e3, 0, "Absolute stress tolerance"))
	        ((Real, relStressTol, 3e-5, 0, "Relative stress tolerance"))
	        ((Real, growDamping, .25, 0, "Damping of cell resizing (0=perfect control, 1=no control at all); see also ``wallDamping`` in :yref:`TriaxialStressController`."))
	        ((int, globUpdate, 5, 0, "How often to recompute average stress, stiffness and unbalaced force."))
	        ((std::string, doneHook, "", 0, "python command to be run when the desired state is reached"))
	        ((Vector3r, maxBodySpan, (Vector3r::Zero()), 0, "maximum body dimension |ycomp|"))
	        ((Matrix3r, stressTensor, (Matrix3r::Zero()), 0, "average stresses, updated at every step (only every globUpdate steps recomputed from interactions if !dynCell)"))
	        ((Vector3r, stress, (Vector3r::Zero()), 0, "diagonal terms of the stress tensor"))
	        ((Vector3r, strain, (Vector3r::Zero()), 0, "cell strain |yupdate|"))
	        ((Vector3r, strainRate, (Vector3r::Zero()), 0, "cell strain rate |yupdate|"))
	        ((Vector3r, stiff, (Vector3r::Zero()), 0, "average stiffness (only every globUpdate steps recomputed from interactions) |yupdate|"))
	        ((Real, currUnbalanced, math::NaN(), 0, "current unbalanced force (updated every globUpdate) |yupdate|"))
	        ((Vector3r, prevGrow, (Vector3r::Zero()), 0, "previous cell grow"))
	        ((Real, mass, math::NaN(), 0, "mass of the cell (user set); if not set and :yref:`dynCell<PeriTriaxController.dynCell>` is used, it will be computed as sum of masses of all particles."))
	        ((Real, externalWork, 0, 0, "Work input from boundary controller.")));
	void action() override;
	// (changes the cell's nextVelGrad only)
	bool keepsKinematics() const override { return true; }
};

class PeriIsoCompressor : public BoundaryController {
public:
	YADE_CLASS_BASE_DOC_ATTRS(PeriIsoCompressor, BoundaryController, "Compress/decompress cloud of spheres by controlling periodic cell size until it reaches prescribed average stress, then moving to next stress value in given stress series.",
	        ((std::vector<Real>, stresses, , 0, "Stresses that should be reached, one after another"))
	        ((Real, charLen, -1., 0, "Characteristic length, should be something like mean particle diameter (default -1=invalid value))"))
	        ((Real, maxSpan, -1., 0, "Maximum body span in terms of bbox, to prevent periodic cell getting too small. |ycomp|"))
	        ((Real, maxUnbalanced, 1e-4, 0, "if actual unbalanced force is smaller than this number, the packing is considered stable,"))
	        ((int, globalUpdateInt, 20, 0, "how often to recompute average stress, stiffness and unbalanced force"))
	        ((int, state, 0, 0, "Where are we at in the stress series"))
	        ((std::string, doneHook, "", 0, "Python command to be run when reaching the last specified stress"))
	        ((bool, keepProportions, true, 0, "Exactly keep proportions of the cell (stress is controlled based on average, not its components"))
	        ((Real, sigma, 0, Attr::readonly, "Current stress value"))
	        ((Real, currUnbalanced, 0, Attr::readonly, "Current value of unbalanced force"))
	        ((Vector3r, sigmaCmp, (Vector3r::Zero()), Attr::hidden, "the diagonal of the last stress tensor computed"))
	        ((Vector3r, stiffCmp, (Vector3r::Zero()), Attr::hidden, "the stiffness of each axis at the last computation"))
	        ((Vector3r, rate, (Vector3r::Zero()), Attr::hidden, "the strain rate set last")));
	void action() override;
	bool keepsKinematics() const override { return true; }
};

}  // namespace yade
