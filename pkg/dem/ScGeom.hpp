// Contact geometry of spheres with spheres, facets, walls and boxes (ScGeom), and the Ig2 functors making it.
#pragma once

#include "core/Dispatching.hpp"
#include "core/Scene.hpp"
#include "pkg/common/Shapes.hpp"
#include "pkg/dem/ContactGeometry.hpp"

#include <optional>

namespace yade {

class Scene;

// what the contact kinematics need of a body
struct KinRef {
	const Vector3r& pos;
	const Vector3r& vel;
	const Vector3r& angVel;
	KinRef(const Vector3r& p, const Vector3r& v, const Vector3r& w) : pos(p), vel(v), angVel(w) { }
	KinRef(const State& s) : pos(s.pos), vel(s.vel), angVel(s.angVel) { }
};

// The periodic cell's shift of an interaction's second body for the contact's kinematics (CellShift: its image at
// x2 + shift2, moving at v2 + the cell's shift velocity), or null: an aperiodic scene, or an interaction within the cell
// (cellDist zero), which the functions then compute exactly as without periodicity. cs is where it is made.
inline const CellShift<Real>* periodicShift(const Scene* sc, const Interaction& I, const Vector3r& shift2, CellShift<Real>& cs) {
	if (!sc || !sc->isPeriodic || !sc->cell || I.cellDist == Vector3i::Zero()) return nullptr;
	cs.dx = S3(shift2), cs.dv = S3(sc->cell->intrShiftVel(I.cellDist));
	return &cs;
}
// Body #2 of an interaction as a contact law sees it: in a periodic cell its image (position and velocity shifted as
// periodicShift gives them: the fused kernels' values), the state itself otherwise. For the laws' go(), which read the
// bodies' states (branch vectors, relative velocities).
class ImageState {
	std::optional<State> image;
	const State*         s;

public:
	ImageState(const Scene& sc, const Interaction& I, const State& s2) : s(&s2) {
		if (!sc.isPeriodic || !sc.cell || I.cellDist == Vector3i::Zero()) return;
		image.emplace(s2);
		image->pos = s2.pos + sc.cell->intrShiftPos(I.cellDist), image->vel = s2.vel + sc.cell->intrShiftVel(I.cellDist);
		s = &*image;
	}
	const State& get() const { return *s; }
};

// the kinematics of the two bodies into c, #2 shifted by sh (or, without it, by shift2 as it always was: zero)
YADE_ALWAYS_INLINE void setShiftedBodies(ContactGeom<Real>& c, const KinRef& st1, const KinRef& st2, const Vector3r& shift2, const CellShift<Real>* sh) {
	if (sh) setBodies(c, S3(st1.pos), S3(st1.vel), S3(st1.angVel), S3(st2.pos), S3(st2.vel), S3(st2.angVel), *sh);
	else setBodies(c, S3(st1.pos), S3(st1.vel), S3(st1.angVel), S3(st2.pos + shift2), S3(st2.vel), S3(st2.angVel), NoShift {});
}

class GenericSpheresContact : public IGeom {
public:
	YADE_CLASS_BASE_DOC_ATTRS(GenericSpheresContact, IGeom, "Class uniting :yref:`ScGeom` and :yref:`L3Geom`, for the purposes of :yref:`GlobalStiffnessTimeStepper`. (It might be removed in the future). Do not use this class directly.",
	        ((Vector3r, normal, (Vector3r::Zero()), 0, "Unit vector oriented along the interaction, from particle #1, towards particle #2. |yupdate|"))
	        ((Vector3r, contactPoint, (Vector3r::Zero()), 0, "some reference point for the interaction (usually in the middle). |ycomp|"))
	        ((Real, refR1, 0, 0, "Reference radius of particle #1. |ycomp|"))
	        ((Real, refR2, 0, 0, "Reference radius of particle #2. |ycomp|")));
};

class ScGeom : public GenericSpheresContact {
public:
	YADE_CLASS_BASE_DOC_ATTRS(ScGeom, GenericSpheresContact, "Class representing :yref:`geometry<IGeom>` of a contact point between two :yref:`bodies<Body>`. It is more general than sphere-sphere contact even though it is primarily focused on spheres contact interactions (reason for the 'Sc' naming); it is also used for representing contacts of a :yref:`Sphere` with non-spherical bodies (:yref:`Facet`, :yref:`Plane`, :yref:`Box`, :yref:`ChainedCylinder`), or between two non-spherical bodies (:yref:`ChainedCylinder`). The contact has 3 DOFs (normal and 2×shear) and uses incremental algorithm for updating shear.",
	        ((Real, penetrationDepth, math::NaN(), 0, "Penetration distance of spheres (positive if overlapping)"))
	        ((Vector3r, shearInc, (Vector3r::Zero()), 0, "Shear displacement increment in the last step"))
	        ((Vector3r, twist_axis, (Vector3r::Zero()), Attr::hidden, "Rotation of the contact plane about the normal during the last step (for rotate)."))
	        ((Vector3r, orthonormal_axis, (Vector3r::Zero()), Attr::hidden, "Rotation of the normal during the last step (for rotate).")));
	// updates normal, and the quantities of the shear-increment algorithm (documentation §2.1.3)
	inline void precompute(const KinRef& st1, const KinRef& st2, Real dt, const Vector3r& currentNormal, bool isNew, const Vector3r& shift2,
	                       bool avoidGranularRatcheting, const CellShift<Real>* sh = nullptr);
	// brings a vector of the contact plane of the previous step into the current one: (Δu)1 and (Δu)2 of §2.1.3
	Vector3r rotate(const Vector3r& u) const { return rotateToPlane(S3(u), S3(orthonormal_axis), S3(twist_axis)).vec(); }
	// relative velocity at the contact (of #2 with respect to #1)
	inline Vector3r getIncidentVel(const KinRef& st1, const KinRef& st2, const Vector3r& shift2, bool avoidGranularRatcheting,
	                               const CellShift<Real>* sh = nullptr) const;
	Vector3r getRelAngVel(const State& st1, const State& st2) const { return st2.angVel - st1.angVel; }
	// the updated geometry (ContactGeom's ScGeom part) into this object
	void store(const ContactGeom<Real>& c) {
		c.n.put(normal), c.contactPoint.put(contactPoint), refR1 = c.r1, refR2 = c.r2, penetrationDepth = c.un;
		c.shearInc.put(shearInc), c.twist.put(twist_axis), c.orth.put(orthonormal_axis);
	}
};

class Ig2_Sphere_Sphere_ScGeom : public IGeomFunctor {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Ig2_Sphere_Sphere_ScGeom, IGeomFunctor, "Create/update a :yref:`ScGeom` instance representing the geometry of a contact point between two :yref:`Spheres<Sphere>` s.",
	        ((Real, interactionDetectionFactor, 1, 0, "Enlarge both radii by this factor (if >1), to permit creation of distant interactions.\n\nInteractionGeometry will be computed when interactionDetectionFactor*(rad1+rad2) > distance.\n\n.. note::\n\t This parameter is functionally coupled with :yref:`Bo1_Sphere_Aabb::aabbEnlargeFactor`, which will create larger bounding boxes and should be of the same value."))
	        ((bool, avoidGranularRatcheting, true, 0, "Define relative velocity so that ratcheting is avoided. It applies for sphere-sphere contacts. It eventualy also apply for sphere-emulating interactions (i.e. convertible into the ScGeom type), if the virtual sphere's motion is defined correctly (see e.g. :yref:`Ig2_Sphere_ChainedCylinder_CylScGeom`).")));
	std::vector<std::string> argTypes() const override { return { "Sphere", "Sphere" }; }
	Real                     sphereDetectionFactor() const override { return interactionDetectionFactor; }
	bool goImpl(Real r1, Real r2, const KinRef& k1, const KinRef& k2, const Vector3r& shift2, bool force, Interaction& I);
	// the geometry of two spheres in contact (or of a real contact that may have just ended), in g
	inline void update(ScGeom& g, Real r1, Real r2, const KinRef& st1, const KinRef& st2, const Vector3r& shift2, bool isNew,
	                   const CellShift<Real>* sh = nullptr) const;
	static inline void updateSpheres(ScGeom& g, Real r1, Real r2, const KinRef& st1, const KinRef& st2, const Vector3r& shift2, bool isNew, Real dt,
	                                 bool avoidGranularRatcheting, const CellShift<Real>* sh = nullptr);
	bool go(const Shape& s1, const Shape& s2, const State& st1, const State& st2, const Vector3r& shift2, bool force, Interaction& I) override;
};

class Ig2_Facet_Sphere_ScGeom : public IGeomFunctor {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Ig2_Facet_Sphere_ScGeom, IGeomFunctor, "Create/update a :yref:`ScGeom` instance representing intersection of :yref:`Facet` and :yref:`Sphere`.",
	        ((Real, shrinkFactor, 0, 0, "The radius of the inscribed circle of the facet is decreased by the value of the sphere's radius multipled by *shrinkFactor*. From the definition of contact point on the surface made of facets, the given surface is not continuous and becomes in effect surface covered with triangular tiles, with gap between the separate tiles equal to the sphere's radius multiplied by 2×*shrinkFactor*. If zero, no shrinking is done."))
	        ((bool, hertzian, false, 0, "Set to true to compute contact radius (:yref:`GenericSpheresContact::refR1`) as 1e8 times the sphere radius (the facet then behaves as a flat body in Hertzian contact models); by default refR1 is twice the sphere radius.")));
	std::vector<std::string> argTypes() const override { return { "Facet", "Sphere" }; }
	bool go(const Shape& s1, const Shape& s2, const State& st1, const State& st2, const Vector3r& shift2, bool force, Interaction& I) override;
};

class Ig2_Wall_Sphere_ScGeom : public IGeomFunctor {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Ig2_Wall_Sphere_ScGeom, IGeomFunctor, "Create/update a :yref:`ScGeom` instance representing intersection of :yref:`Wall` and :yref:`Sphere`.",
	        ((bool, hertzian, false, 0, "Set to true to compute contact radius (:yref:`GenericSpheresContact::refR1`) as 1e8 times the sphere radius; by default refR1 is the sphere radius."))
	        ((bool, noRatch, true, 0, "Avoid granular ratcheting")));
	std::vector<std::string> argTypes() const override { return { "Wall", "Sphere" }; }
	bool                     wallSphereTest() const override { return true; }
	bool go(const Shape& s1, const Shape& s2, const State& st1, const State& st2, const Vector3r& shift2, bool force, Interaction& I) override;
	// the geometry of a wall and a sphere of radius r whose centre is `dist` from the wall along its axis (existing
	// contact when !isNew: its side is kept)
	inline void update(ScGeom& g, const Wall& w, Real r, Real dist, const KinRef& st1, const KinRef& st2, const Vector3r& shift2, bool isNew, Real dt,
	                   const CellShift<Real>* sh = nullptr) const;
};

class Ig2_Box_Sphere_ScGeom : public IGeomFunctor {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Ig2_Box_Sphere_ScGeom, IGeomFunctor, "Create an interaction geometry :yref:`ScGeom` from :yref:`Box` and :yref:`Sphere`, representing the box with a projected virtual sphere of same radius.",
	        ((Real, interactionDetectionFactor, 1, 0, "Enlarge sphere radii by this factor (if >1), to permit creation of distant interactions.\n\nInteractionGeometry will be computed when interactionDetectionFactor*(rad1+rad2) > distance.\n\n.. note::\n\t This parameter is functionally coupled with :yref:`Bo1_Sphere_Aabb::aabbEnlargeFactor`, which will create larger bounding boxes and should be of the same value.")));
	std::vector<std::string> argTypes() const override { return { "Box", "Sphere" }; }
	bool go(const Shape& s1, const Shape& s2, const State& st1, const State& st2, const Vector3r& shift2, bool force, Interaction& I) override;
};

// ---------- inline: the shared functions of pkg/dem/ContactGeometry.hpp on the objects ----------
// the contact's values as the laws' formulas read them (ContactGeom), from g and the bodies (#2 shifted by shift2)
YADE_ALWAYS_INLINE ContactGeom<Real> contactGeomOf(const ScGeom& g, const KinRef& st1, const KinRef& st2, const Vector3r& shift2, Real dt,
                                                   const CellShift<Real>* sh = nullptr) {
	ContactGeom<Real> c;
	setShiftedBodies(c, st1, st2, shift2, sh);
	c.n = S3(g.normal), c.contactPoint = S3(g.contactPoint), c.un = g.penetrationDepth, c.r1 = g.refR1, c.r2 = g.refR2;
	c.orth = S3(g.orthonormal_axis), c.twist = S3(g.twist_axis), c.shearInc = S3(g.shearInc), c.dt = dt;
	return c;
}

YADE_ALWAYS_INLINE Vector3r ScGeom::getIncidentVel(const KinRef& st1, const KinRef& st2, const Vector3r& shift2, bool avoidGranularRatcheting,
                                                   const CellShift<Real>* sh) const {
	return incidentVel(contactGeomOf(*this, st1, st2, shift2, 0, sh), avoidGranularRatcheting).vec();
}

YADE_ALWAYS_INLINE void ScGeom::precompute(const KinRef& st1, const KinRef& st2, Real dt, const Vector3r& currentNormal, bool isNew, const Vector3r& shift2,
                               bool avoidGranularRatcheting, const CellShift<Real>* sh) {
	ContactGeom<Real> c = contactGeomOf(*this, st1, st2, shift2, dt, sh);
	c.n                 = S3(currentNormal);
	if (!isNew) contactIncrements(c, S3(normal), avoidGranularRatcheting);
	else c.orth = c.twist = S3::zero(), c.shearInc = shearIncOf(c.n, incidentVel(c, avoidGranularRatcheting), dt);
	c.orth.put(orthonormal_axis), c.twist.put(twist_axis), c.n.put(normal), c.shearInc.put(shearInc);
}

YADE_ALWAYS_INLINE void Ig2_Sphere_Sphere_ScGeom::update(ScGeom& g, Real r1, Real r2, const KinRef& st1, const KinRef& st2, const Vector3r& shift2,
                                                         bool isNew, const CellShift<Real>* sh) const {
	updateSpheres(g, r1, r2, st1, st2, shift2, isNew, scene->dt, avoidGranularRatcheting, sh);
}

YADE_ALWAYS_INLINE void Ig2_Sphere_Sphere_ScGeom::updateSpheres(ScGeom& g, Real r1, Real r2, const KinRef& st1, const KinRef& st2, const Vector3r& shift2,
                                                                bool isNew, Real dt, bool avoidGranularRatcheting, const CellShift<Real>* sh) {
	ContactGeom<Real> c;
	setShiftedBodies(c, st1, st2, shift2, sh);
	c.dt = dt;
	sphereSphereGeom(c, r1, r2);
	if (!isNew) contactIncrements(c, S3(g.normal), avoidGranularRatcheting);
	else c.orth = c.twist = S3::zero(), c.shearInc = shearIncOf(c.n, incidentVel(c, avoidGranularRatcheting), dt);
	g.store(c);
}

YADE_ALWAYS_INLINE void Ig2_Wall_Sphere_ScGeom::update(ScGeom& g, const Wall& w, Real r, Real dist, const KinRef& st1, const KinRef& st2, const Vector3r& shift2,
                                                       bool isNew, Real dt, const CellShift<Real>* sh) const {
	// which side: by the wall's sense, or by where the sphere is
	Real side;
	if (w.sense == 0) {
		if (!isNew) side = g.normal[w.axis] >= 0 ? 1 : -1;  // keep the side of an existing contact
		else side = dist >= 0 ? 1 : -1;
	} else side = w.sense;
	ContactGeom<Real> c;
	setShiftedBodies(c, st1, st2, shift2, sh);
	c.dt = dt;
	wallSphereGeom(c, w.axis, side, dist, r, hertzian ? Real(1e8) * r : r);
	if (!isNew) contactIncrements(c, S3(g.normal), noRatch);
	else c.orth = c.twist = S3::zero(), c.shearInc = shearIncOf(c.n, incidentVel(c, noRatch), dt);
	g.store(c);
}

}  // namespace yade
