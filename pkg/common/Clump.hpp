// Clumps: rigid aggregates of bodies (documentation §2.1 "Clumps (rigid aggregates)", user's manual "Clumping
// particles together"). A clump is a body of its own (shape Clump, no bound, aspherical) whose members carry its id in
// Body::clumpId; NewtonIntegrator moves the clump from the members' summed forces and places the members after it.
#pragma once

#include "core/Scene.hpp"

namespace yade {

class Clump : public Shape {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Clump, Shape, "Rigid aggregate of bodies",
	        ((std::vector<int>, ids, , Attr::noSave, "Ids of constituent particles (only informative; direct modifications will have no effect)."))
	        ((std::vector<int>, memberIds, , Attr::hidden, "The members' ids, in the order of relPos and relOri (what NewtonIntegrator moves)."))
	        ((std::vector<Vector3r>, relPos, , Attr::hidden, "Each member's position in the clump's local (principal) axes, relative to its centroid."))
	        ((std::vector<Real>, relOri, , Attr::hidden, "Each member's orientation relative to the clump's, as four numbers w, x, y, z per member."))
	        ((Real, volume, 0, Attr::hidden, "Volume of the clump: the members' volumes summed, or the volume of the grid's cells inside them (discretization > 0)."))
	        ((int, discretization, 0, Attr::hidden, "The discretization its mass and inertia were last computed with (used again when a member is erased).")));
	void        postLoad(const std::string&) override { ids = memberIds; }
	size_t      size() const { return memberIds.size(); }
	Quaternionr memberOri(size_t k) const { return Quaternionr(relOri[4 * k], relOri[4 * k + 1], relOri[4 * k + 2], relOri[4 * k + 3]); }
};

// The operations of the body container on clumps (O.bodies.clump, appendClumped, ...). Arguments are checked by the
// callers' front (the binding) where noted; these raise ValueError / IndexError naming what is wrong otherwise,
// before changing anything.
namespace clumps {
	// Mass, volume, centroid and inertia tensor (global axes, about the centroid) of a set of members
	struct MassProps {
		Real     mass = 0, volume = 0;
		Vector3r centroid = Vector3r::Zero();
		Matrix3r inertia  = Matrix3r::Zero();
	};
	// discretization <= 0: the members' masses, volumes and inertias summed (parallel axes); > 0: the spheres
	// integrated over a regular grid of cells of size L_min/discretization inside their bounding box (a cell counts
	// once, with the density of the first member containing its centre), other members summed
	MassProps massProps(const std::vector<const Body*>& members, int discretization);
	// ValueError when a member's position is not finite, or the grid would have more than maxGridCells cells
	constexpr double maxGridCells = 2e7;
	void             checkGrid(const std::vector<const Body*>& members, int discretization);
	// volume of the intersection of two spheres of radii r1, r2 at distance d
	Real lensVolume(Real r1, Real r2, Real d);
	// the body of clump id (ValueError naming it when id is not a clump)
	Body& clumpBody(Scene& s, Body::id_t id, const char* where);
	// Clumps existing standalone bodies (checked: they exist, are standalone, not twice, at least one) into a new
	// clump body appended to the scene; returns its id. The clump moves with the members' momentum.
	Body::id_t make(Scene& s, const std::vector<Body::id_t>& members, int discretization);
	// mass, volume, centroid, principal inertia and orientation again from the members, and their relative placement;
	// keepMotion: the clump's rigid motion stays (else it is taken from the members' momenta); the members' velocities
	// are set to the clump's rigid motion
	void updateProperties(Scene& s, Body& clump, int discretization, bool keepMotion);
	// O.bodies.erase(id, eraseClumpMembers) (false if there is no such body)
	bool erase(Scene& s, Body::id_t id, bool eraseMembers);
	// O.bodies.addToClump, releaseFromClump (false: c has two members, nothing released)
	void addTo(Scene& s, const std::vector<Body::id_t>& bodies, Body::id_t c, int discretization);
	bool release(Scene& s, Body::id_t b, Body::id_t c, int discretization);
	// O.bodies.replaceByClumps: per template its relative radii and positions
	struct Template {
		std::vector<Real>     radii;
		std::vector<Vector3r> pos;
	};
	std::vector<std::pair<Body::id_t, std::vector<Body::id_t>>> replaceByClumps(Scene& s, const std::vector<Template>& templates,
	                                                                            const std::vector<Real>& amounts, int discretization);
	// O.bodies.getRoundness, updateClumpProperties
	Real roundness(Scene& s, const std::vector<Body::id_t>& exclude);
	void updateAll(Scene& s, const std::vector<Body::id_t>& exclude, int discretization);
	// utils.growParticles: members' sizes and places about the centroid by m (mass by m³, inertia by m⁵ if updateMass)
	void grow(Scene& s, Body& clump, Real m, bool updateMass);
	// what may interact and what moves together changed: the collider runs again, the contact loop and the sphere
	// arrays forget what they knew
	void changed();
}  // namespace clumps

}  // namespace yade
