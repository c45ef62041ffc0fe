// The geometry of a contact of a sphere with a sphere or a wall (ScGeom), as stateless functions over the number type T
// (Real, or Lanes for four contacts at once): the Ig2 functors' go() and every fused kernel of a law compose these, so
// the generic and the fast path agree to the bit by construction (documentation §2.1.3 for the shear increment).
#pragma once

#include "pkg/dem/ContactMath.hpp"

namespace yade {

// What a contact law may read of a contact after its geometry is updated: ScGeom's values (the normal n, from #1
// towards #2, the penetration depth un, the contact point, the reference radii, the rotations orth and twist of the
// contact plane since the previous step, the shear increment) and the bodies' kinematics (x2 with the periodic shift,
// v2 with the shift's velocity), so that a law needing relative velocities computes them from the same values.
template <class T> struct ContactGeom {
	V3<T> n, contactPoint;
	T     un, r1, r2;
	V3<T> orth, twist, shearInc;
	V3<T> x1, v1, w1, x2, v2, w2;
	T     dt;
};

// The periodic cell's part of a contact: the shift of body #2's image (its position) and the velocity of that image
// relative to the body (the velocity gradient times the cell's shift). NoShift is the aperiodic scene's: nothing added.
struct NoShift { };
template <class T> struct CellShift {
	V3<T> dx, dv;
};
template <class T> YADE_ALWAYS_INLINE V3<T> shiftedPos(const V3<T>& x, NoShift) { return x + V3<T>::zero(); }  // (the Ig2's zero shift: +0)
template <class T> YADE_ALWAYS_INLINE V3<T> shiftedVel(const V3<T>& v, NoShift) { return v; }
template <class T> YADE_ALWAYS_INLINE V3<T> shiftedPos(const V3<T>& x, const CellShift<T>& s) { return x + s.dx; }
template <class T> YADE_ALWAYS_INLINE V3<T> shiftedVel(const V3<T>& v, const CellShift<T>& s) { return v + s.dv; }
// one coordinate of #2's position (ax: 0, 1, 2)
YADE_ALWAYS_INLINE Real shiftedCoord(Real x, int, NoShift) { return x; }
YADE_ALWAYS_INLINE Real shiftedCoord(Real x, int ax, const CellShift<Real>& s) { return x + (ax == 0 ? s.dx.x : ax == 1 ? s.dx.y : s.dx.z); }

// the kinematics of the two bodies, #2 shifted (positions, velocities, angular velocities)
template <class T, class Shift>
YADE_ALWAYS_INLINE void setBodies(ContactGeom<T>& g, const V3<T>& x1, const V3<T>& v1, const V3<T>& w1, const V3<T>& x2, const V3<T>& v2, const V3<T>& w2,
                                  const Shift& s) {
	g.x1 = x1, g.v1 = v1, g.w1 = w1;
	g.x2 = shiftedPos(x2, s), g.v2 = shiftedVel(v2, s), g.w2 = w2;
}

// Ig2_Sphere_Sphere_ScGeom: normal, penetration, contact point and reference radii of two spheres (x1, x2 in g)
template <class T> YADE_ALWAYS_INLINE void sphereSphereGeom(ContactGeom<T>& g, T r1, T r2) {
	V3<T>   n    = g.x2 - g.x1;
	const T dist = laneSqrt(dot(n, n));
	g.n          = n / dist;
	g.un         = r1 + r2 - dist;
	g.contactPoint = g.x1 + (r1 - splat<T>(0.5) * g.un) * g.n;
	g.r1 = r1, g.r2 = r2;
}

// Ig2_Wall_Sphere_ScGeom: a wall (#1) normal to axis `ax`, on side `side` (+1/-1) of it the sphere (#2) of radius r,
// whose centre is `dist` from the wall along the axis; r1 the wall's reference radius
YADE_ALWAYS_INLINE void wallSphereGeom(ContactGeom<Real>& g, int ax, Real side, Real dist, Real r, Real r1) {
	g.n                 = S3(ax == 0 ? side : Real(0), ax == 1 ? side : Real(0), ax == 2 ? side : Real(0));
	g.un                = r - side * dist;
	g.contactPoint      = g.x2 - (r - Real(0.5) * g.un) * g.n;
	g.r1 = r1, g.r2 = r;
}

// The shear increment's parts (ScGeom::precompute). The rotation of the contact plane in the step: the normal's own
// (orth, from the previous normal n0) and the twist about the normal (half the summed angular velocities)
template <class T> YADE_ALWAYS_INLINE V3<T> twistOf(const V3<T>& n, const V3<T>& ws, T dt) { return (dt * splat<T>(0.5) * dot(n, ws)) * n; }
template <class T> YADE_ALWAYS_INLINE V3<T> orthOf(const V3<T>& n0, const V3<T>& n) { return cross(n0, n); }
// the relative velocity of #2 with respect to #1 at the contact: McNamara's (avoidGranularRatcheting: the branch vectors
// scaled to the reference radii), v12 = (r1+r2)/l (v2-v1) - (r2 w2 + r1 w1) x n with l = r1+r2-un
template <class T> YADE_ALWAYS_INLINE V3<T> mcNamaraVel(const V3<T>& n, T un, T r1, T r2, const V3<T>& dv, const V3<T>& wr) {
	const T alpha = (r1 + r2) / (r1 + r2 - un);
	return alpha * dv - cross(wr, n);
}
// or the velocities of both bodies at the contact point
template <class T> YADE_ALWAYS_INLINE V3<T> contactPointVel(const ContactGeom<T>& g) {
	const V3<T> c1x = g.contactPoint - g.x1, c2x = g.contactPoint - g.x2;
	return (g.v2 + cross(g.w2, c2x)) - (g.v1 + cross(g.w1, c1x));
}
template <class T> YADE_ALWAYS_INLINE V3<T> incidentVel(const ContactGeom<T>& g, bool avoidGranularRatcheting) {
	if (avoidGranularRatcheting) return mcNamaraVel(g.n, g.un, g.r1, g.r2, g.v2 - g.v1, g.r2 * g.w2 + g.r1 * g.w1);
	return contactPointVel(g);
}
// the tangential part of a relative velocity, times dt
template <class T> YADE_ALWAYS_INLINE V3<T> shearIncOf(const V3<T>& n, V3<T> relVel, T dt) {
	relVel = relVel - dot(n, relVel) * n;
	return relVel * dt;
}
// the increments of an existing contact, whose normal was n0, after its new normal and penetration are in g
template <class T> YADE_ALWAYS_INLINE void contactIncrements(ContactGeom<T>& g, const V3<T>& n0, bool avoidGranularRatcheting) {
	g.orth     = orthOf(n0, g.n);
	g.twist    = twistOf(g.n, g.w1 + g.w2, g.dt);
	g.shearInc = shearIncOf(g.n, incidentVel(g, avoidGranularRatcheting), g.dt);
}
// a vector of the contact plane of the previous step brought into the current one ((Δu)1 and (Δu)2 of §2.1.3)
template <class T> YADE_ALWAYS_INLINE V3<T> rotateToPlane(const V3<T>& u, const V3<T>& orth, const V3<T>& twist) {
	return u - cross(u, orth) - cross(u, twist);
}

}  // namespace yade
