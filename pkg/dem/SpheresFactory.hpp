// Engines that add spheres while the simulation runs, at a mass flow rate, in a region: SpheresFactory (the
// common part), BoxFactory, CircularFactory. See doc/decisions.md, "Factories".
#pragma once

#include "core/Scene.hpp"

namespace yade {

class SpheresFactory : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(SpheresFactory, GlobalEngine, "Engine for spitting spheres based on mass flow rate, particle size distribution etc. Initial velocity of particles is given by *vMin*, *vMax*, the *massFlowRate* determines how many particles to generate at each step. When *goalMass* is attained or positive *maxParticles* is reached, the engine does not produce particles anymore. Geometry of the region should be defined in a derived engine by overridden SpheresFactory::pickRandomPosition().\n\nA sample script for this engine is in scripts/spheresFactory.py.",
	        ((Real, massFlowRate, math::NaN(), 0, "Mass flow rate [kg/s]"))
	        ((Real, rMin, math::NaN(), 0, "Minimum radius of generated spheres (uniform distribution)"))
	        ((Real, rMax, math::NaN(), 0, "Maximum radius of generated spheres (uniform distribution)"))
	        ((Real, vMin, math::NaN(), 0, "Minimum velocity norm of generated spheres (uniform distribution)"))
	        ((Real, vMax, math::NaN(), 0, "Maximum velocity norm of generated spheres (uniform distribution)"))
	        ((Real, vAngle, math::NaN(), 0, "Maximum angle by which the initial sphere velocity deviates from the normal."))
	        ((Vector3r, normal, (Vector3r::Constant(math::NaN())), 0, "Orientation of the region's geometry, direction of particle's velocites if normalVel is not set."))
	        ((Vector3r, normalVel, (Vector3r::Constant(math::NaN())), 0, "Direction of particle's velocites."))
	        ((int, materialId, -1, 0, "Shared material id to use for newly created spheres (can be negative to count from the end)"))
	        ((int, mask, -1, 0, "groupMask to apply for newly created spheres"))
	        ((Vector3r, color, (Vector3r(-1, -1, -1)), 0, "Use the color for newly created particles, if specified"))
	        ((std::vector<int>, ids, , 0, "ids of created bodies"))
	        ((Real, totalMass, 0, 0, "Mass of spheres that was produced so far. |yupdate|"))
	        ((Real, totalVolume, 0, 0, "Volume of spheres that was produced so far. |yupdate|"))
	        ((Real, goalMass, 0, 0, "Total mass that should be attained at the end of the current step. |yupdate|"))
	        ((int, maxParticles, 100, 0, "The number of particles at which to stop generating new ones regardless of massFlowRate. if maxParticles=-1 - this parameter is ignored ."))
	        ((Real, maxMass, -1, 0, "Maximal mass at which to stop generating new particles regardless of massFlowRate. if maxMass=-1 - this parameter is ignored."))
	        ((int, numParticles, 0, 0, "Cummulative number of particles produces so far |yupdate|"))
	        ((bool, silent, false, 0, "If true no complain about excessing maxAttempt but disable the factory (by set massFlowRate=0)."))
	        ((std::string, blockedDOFs, "", 0, "Blocked degress of freedom"))
	        ((std::vector<Real>, PSDsizes, , 0, "PSD-dispersion, sizes of cells, Diameter [m]"))
	        ((std::vector<Real>, PSDcum, , 0, "PSD-dispersion, cumulative procent meanings [-]"))
	        ((bool, PSDcalculateMass, true, 0, "PSD-Input is in mass (true), otherwise the number of particles will be considered."))
	        ((bool, stopIfFailed, true, 0, "If true, the SpheresFactory stops (sets massFlowRate=0), when maximal number of attempts to insert particle exceed."))
	        ((bool, exactDiam, true, 0, "If true, the particles only with the defined in PSDsizes diameters will be created. Otherwise the diameter will be randomly chosen in the range [PSDsizes[i-1]:PSDsizes[i]], in this case the length of PSDsizes should be more on 1, than the length of PSDcum."))
	        ((int, maxAttempt, 5000, 0, "Maximum number of attempts to position a new sphere randomly."))
	        ((std::vector<Real>, PSDdone, , Attr::hidden, "Material (mass or number) produced so far in each class of the PSD."))
	        ((long long, rngSeed, 0, Attr::hidden, "Seed of the engine's random numbers (0: chosen at the first step)."))
	        ((long long, rngCount, 0, Attr::hidden, "Random numbers drawn so far.")));
	void action() override;
	// (adds bodies through the body container, which marks the scene's arrays stale itself; moves no body)
	bool keepsKinematics() const override { return true; }

protected:
	// a random position for a sphere of radius r in the region (uniform); the region's parameters are checked first
	virtual void     checkRegion() const;
	virtual Vector3r pickRandomPosition(Real r);
	// a box holding the region
	virtual void     regionBox(Vector3r& lo, Vector3r& hi) const;
	// a uniform number in [0,1) (counter-based: the state is the two saved integers)
	Real             random01();

private:
	Real pickRadius(int& cls);
};

class BoxFactory : public SpheresFactory {
public:
	YADE_CLASS_BASE_DOC_ATTRS(BoxFactory, SpheresFactory, "Box geometry of the SpheresFactory region, given by extents and center",
	        ((Vector3r, extents, (Vector3r::Constant(math::NaN())), 0, "Extents of the region"))
	        ((Vector3r, center, (Vector3r::Constant(math::NaN())), 0, "Center of the region")));

protected:
	void     checkRegion() const override;
	Vector3r pickRandomPosition(Real r) override;
	void     regionBox(Vector3r& lo, Vector3r& hi) const override;
};

class CircularFactory : public SpheresFactory {
public:
	YADE_CLASS_BASE_DOC_ATTRS(CircularFactory, SpheresFactory, "Circular geometry of the SpheresFactory region. It can be disk (given by radius and center), or cylinder (given by radius, length and center).",
	        ((Real, radius, math::NaN(), 0, "Radius of the region"))
	        ((Real, length, 0, 0, "Length of the cylindrical region (0 by default)"))
	        ((Vector3r, center, (Vector3r::Constant(math::NaN())), 0, "Center of the region")));

protected:
	void     checkRegion() const override;
	Vector3r pickRandomPosition(Real r) override;
	void     regionBox(Vector3r& lo, Vector3r& hi) const override;
};

}  // namespace yade
