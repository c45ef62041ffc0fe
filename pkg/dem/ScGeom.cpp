#include "pkg/dem/ScGeom.hpp"
#include "core/Scene.hpp"
#include "pkg/common/Shapes.hpp"

namespace yade {

YADE_ABSTRACT(GenericSpheresContact)
YADE_PLUGIN(ScGeom)
YADE_PLUGIN(Ig2_Sphere_Sphere_ScGeom)
YADE_PLUGIN(Ig2_Facet_Sphere_ScGeom)
YADE_PLUGIN(Ig2_Wall_Sphere_ScGeom)
YADE_PLUGIN(Ig2_Box_Sphere_ScGeom)

static ScGeom& scGeomOf(Interaction& I, bool& isNew) {
	isNew = !I.geom;
	if (isNew) I.geom = std::make_shared<ScGeom>();
	return static_cast<ScGeom&>(*I.geom);
}

bool Ig2_Sphere_Sphere_ScGeom::go(const Shape& sh1, const Shape& sh2, const State& st1, const State& st2, const Vector3r& shift2, bool force, Interaction& I) {
	return goImpl(static_cast<const Sphere&>(sh1).radius, static_cast<const Sphere&>(sh2).radius, st1, st2, shift2, force, I);
}
bool Ig2_Sphere_Sphere_ScGeom::goImpl(Real r1, Real r2, const KinRef& st1, const KinRef& st2, const Vector3r& shift2, bool force, Interaction& I) {
	Real d2 = ((st2.pos + shift2) - st1.pos).squaredNorm();
	if (!force && !I.isReal() && d2 > math::pow2(interactionDetectionFactor * (r1 + r2))) return false;
	bool            isNew;
	ScGeom&         g = scGeomOf(I, isNew);
	CellShift<Real> cs;
	update(g, r1, r2, st1, st2, shift2, isNew, periodicShift(scene, I, shift2, cs));
	return true;
}

namespace {
	// closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5)
	Vector3r closestOnTriangle(const Vector3r& p, const Vector3r& a, const Vector3r& b, const Vector3r& c) {
		Vector3r ab = b - a, ac = c - a, ap = p - a;
		Real     d1 = ab.dot(ap), d2 = ac.dot(ap);
		if (d1 <= 0 && d2 <= 0) return a;
		Vector3r bp = p - b;
		Real     d3 = ab.dot(bp), d4 = ac.dot(bp);
		if (d3 >= 0 && d4 <= d3) return b;
		Real vc = d1 * d4 - d3 * d2;
		if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
		Vector3r cp = p - c;
		Real     d5 = ab.dot(cp), d6 = ac.dot(cp);
		if (d6 >= 0 && d5 <= d6) return c;
		Real vb = d5 * d2 - d1 * d6;
		if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
		Real va = d3 * d6 - d5 * d4;
		if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
		Real denom = 1 / (va + vb + vc);
		return a + ab * (vb * denom) + ac * (vc * denom);
	}
}

bool Ig2_Facet_Sphere_ScGeom::go(const Shape& sh1, const Shape& sh2, const State& st1, const State& st2, const Vector3r& shift2, bool force, Interaction& I) {
	const Facet& f = static_cast<const Facet&>(sh1);
	const Real   r = static_cast<const Sphere&>(sh2).radius;
	// sphere centre in the facet's local coordinates
	Vector3r cl = st1.ori.conjugate() * (st2.pos + shift2 - st1.pos);
	Real     L  = f.normal.dot(cl);
	if (!force && !I.isReal() && math::abs(L) > r) return false;
	Vector3r a = f.vertices[0], b = f.vertices[1], c = f.vertices[2];
	if (shrinkFactor > 0) {
		// shrink the triangle towards its inscribed-circle centre (the local origin) by r*shrinkFactor
		Real sh = r * shrinkFactor, k = f.icr > 0 ? std::max(Real(0), (f.icr - sh) / f.icr) : Real(1);
		a *= k, b *= k, c *= k;
	}
	Vector3r cp   = closestOnTriangle(cl, a, b, c);
	Vector3r d    = cl - cp;
	Real     dist = d.norm();
	if (!force && !I.isReal() && dist > r) return false;
	Vector3r nLoc;
	if (dist > 1e-12 * r) nLoc = d / dist;
	else nLoc = (L >= 0 ? f.normal : Vector3r(-f.normal));
	Vector3r n = st1.ori * nLoc;  // from the facet towards the sphere
	bool     isNew;
	ScGeom&  g         = scGeomOf(I, isNew);
	g.penetrationDepth = r - dist;
	g.contactPoint     = st2.pos + shift2 - (r - Real(0.5) * g.penetrationDepth) * n;
	g.refR1            = hertzian ? Real(1e8) * r : 2 * r;
	g.refR2            = r;
	CellShift<Real> cs;
	g.precompute(st1, st2, scene->dt, n, isNew, shift2, false, periodicShift(scene, I, shift2, cs));
	return true;
}

bool Ig2_Wall_Sphere_ScGeom::go(const Shape& sh1, const Shape& sh2, const State& st1, const State& st2, const Vector3r& shift2, bool force, Interaction& I) {
	const Wall& w    = static_cast<const Wall&>(sh1);
	const Real  r    = static_cast<const Sphere&>(sh2).radius;
	Real        dist = st2.pos[w.axis] + shift2[w.axis] - st1.pos[w.axis];
	if (!force && !I.isReal() && math::abs(dist) > r) return false;
	bool            isNew;
	ScGeom&         g = scGeomOf(I, isNew);
	CellShift<Real> cs;
	update(g, w, r, dist, st1, st2, shift2, isNew, scene->dt, periodicShift(scene, I, shift2, cs));
	return true;
}

bool Ig2_Box_Sphere_ScGeom::go(const Shape& sh1, const Shape& sh2, const State& st1, const State& st2, const Vector3r& shift2, bool force, Interaction& I) {
	const Box& bx = static_cast<const Box&>(sh1);
	const Real r  = static_cast<const Sphere&>(sh2).radius * interactionDetectionFactor;
	Vector3r   cl = st1.ori.conjugate() * (st2.pos + shift2 - st1.pos);  // sphere centre in box coordinates
	Vector3r   cp = cl.cwiseMax(-bx.extents).cwiseMin(bx.extents);
	Vector3r   d  = cl - cp;
	Real       dist;
	Vector3r   nLoc;
	if (d.squaredNorm() > 0) {
		dist = d.norm();
		if (!force && !I.isReal() && dist > r) return false;
		nLoc = d / dist;
	} else {
		// centre inside the box: leave through the nearest face
		Vector3r depth = bx.extents - cl.cwiseAbs();
		int      ax;
		depth.minCoeff(&ax);
		nLoc     = Vector3r::Zero();
		nLoc[ax] = cl[ax] >= 0 ? 1 : -1;
		dist     = -depth[ax];
	}
	Vector3r n = st1.ori * nLoc;
	bool     isNew;
	ScGeom&  g         = scGeomOf(I, isNew);
	Real     rs        = static_cast<const Sphere&>(sh2).radius;
	g.penetrationDepth = rs - dist;
	g.contactPoint     = st2.pos + shift2 - (rs - Real(0.5) * g.penetrationDepth) * n;
	g.refR1            = rs;
	g.refR2            = rs;
	CellShift<Real> cs;
	g.precompute(st1, st2, scene->dt, n, isNew, shift2, false, periodicShift(scene, I, shift2, cs));
	return true;
}

}  // namespace yade
