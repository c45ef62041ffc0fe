#include "pkg/dem/FrictPhys.hpp"
#include "core/Scene.hpp"
#include "pkg/dem/Materials.hpp"
#include "pkg/dem/ScGeom.hpp"

#include <omp.h>

namespace yade {

YADE_PLUGIN(MatchMaker)
YADE_ABSTRACT(NormPhys)
YADE_ABSTRACT(NormShearPhys)
YADE_PLUGIN(FrictPhys)
YADE_PLUGIN(Ip2_FrictMat_FrictMat_FrictPhys)
YADE_PLUGIN(Law2_ScGeom_FrictPhys_CundallStrack)

void MatchMaker::postLoad(const std::string&) {
	static const char* ok[] = { "avg", "min", "max", "harmAvg", "val", "zero" };
	for (const char* a : ok)
		if (algo == a) return;
	std::string bad = algo;
	algo            = "avg";
	throw ValueError("MatchMaker.algo must be one of 'avg', 'min', 'max', 'harmAvg', 'val', 'zero' (not '" + bad + "').");
}
Real MatchMaker::computeFallback(Real v1, Real v2) const {
	if (algo == "avg") return (v1 + v2) / 2;
	if (algo == "min") return std::min(v1, v2);
	if (algo == "max") return std::max(v1, v2);
	if (algo == "harmAvg") return 2 * v1 * v2 / (v1 + v2);
	if (algo == "val") return val;
	if (algo == "zero") return 0;
	throw ValueError("MatchMaker: unknown algo '" + algo + "'.");
}
Real MatchMaker::operator()(int id1, int id2, Real v1, Real v2) const {
	for (const Vector3r& m : matches)
		if ((int(m[0]) == id1 && int(m[1]) == id2) || (int(m[0]) == id2 && int(m[1]) == id1)) return m[2];
	return computeFallback(v1, v2);
}

void Ip2_FrictMat_FrictMat_FrictPhys::go(const std::shared_ptr<Material>& b1, const std::shared_ptr<Material>& b2, Interaction& I) {
	if (I.phys) return;
	const FrictMat& m1   = static_cast<const FrictMat&>(*b1);
	const FrictMat& m2   = static_cast<const FrictMat&>(*b2);
	auto*           geom = dynamic_cast<GenericSpheresContact*>(I.geom.get());
	if (!geom) throw std::runtime_error("Ip2_FrictMat_FrictMat_FrictPhys needs a GenericSpheresContact geometry (ScGeom), not " + I.geom->getClassName() + ".");
	auto p = std::make_shared<FrictPhys>();
	Real Ra = geom->refR1 > 0 ? geom->refR1 : geom->refR2;
	Real Rb = geom->refR2 > 0 ? geom->refR2 : geom->refR1;
	Real Ea = m1.young, Eb = m2.young, Va = m1.poisson, Vb = m2.poisson;
	// harmonic average of the stiffnesses k_i = E_i D_i (D_i = 2 R_i)
	Real Kn = 2 * Ea * Ra * Eb * Rb / (Ea * Ra + Eb * Rb);
	Real Ks = 2 * Ea * Ra * Va * Eb * Rb * Vb / (Ea * Ra * Va + Eb * Rb * Vb);
	if (!(Ea * Ra * Va + Eb * Rb * Vb > 0)) Ks = 0;  // both poisson zero: no shear stiffness (avoid 0/0)
	Real frictionAngle = frictAngle ? (*frictAngle)(m1.id, m2.id, m1.frictionAngle, m2.frictionAngle) : std::min(m1.frictionAngle, m2.frictionAngle);
	p->tangensOfFrictionAngle = std::tan(frictionAngle);
	p->kn                     = kn ? (*kn)(m1.id, m2.id, Kn, Kn) : Kn;
	p->ks                     = ks ? (*ks)(m1.id, m2.id, Ks, Ks) : Ks;
	I.phys                    = p;
}

namespace {
	// The law's energies, for apply() and for the scalar kernel below: the work of a slip (slipDotFs:
	// (trial - fs)·fs) and the elastic potential (fn2, fs2: the squared forces), each added under its name
	YADE_ALWAYS_INLINE Real slipWork(Real ks, Real slipDotFs) { return ks > 0 ? (1 / ks) * slipDotFs : Real(0); }
	// (the slots per thread, in the initial-exec model: the library is loaded with the program, and a general-dynamic
	// thread-local costs a call per access)
	YADE_ALWAYS_INLINE void addPlastDissip(Scene& sc, Real dissip) {
		__attribute__((tls_model("initial-exec"))) static thread_local EnergyTracker::Slot slot;
		sc.energy->addDeferrable("plastDissip", dissip, false, slot);
	}
	YADE_ALWAYS_INLINE void addElastPotential(Scene& sc, Real kn, Real ks, Real fn2, Real fs2) {
		__attribute__((tls_model("initial-exec"))) static thread_local EnergyTracker::Slot slot;
		sc.energy->addDeferrable("elastPotential", Real(0.5) * (kn > 0 ? fn2 / kn : 0) + Real(0.5) * (ks > 0 ? fs2 / ks : 0), true, slot);
	}
}

// The law on one contact, on local values stored at the end; pos1/pos2 are the bodies' positions (read for the torques
// only without sphericalBodies); force/torque are the buffers to add to (ids within their size).
YADE_ALWAYS_INLINE bool Law2_ScGeom_FrictPhys_CundallStrack::apply(ScGeom& geom, FrictPhys& phys, Body::id_t id1, Body::id_t id2, const Vector3r* pos1,
                                                                   const Vector3r* pos2, Vector3r* force, Vector3r* torque) {
	const Real un = geom.penetrationDepth;
	if (un < 0) {
		if (neverErase) {
			phys.shearForce  = Vector3r::Zero();
			phys.normalForce = Vector3r::Zero();
			return true;
		}
		return false;
	}
	const Vector3r n  = geom.normal;
	const Vector3r fn = phys.kn * std::max(un, Real(0)) * n;
	// shear: bring the previous force into the current contact plane, then add the increment (§2.1.3, §2.1.4)
	Vector3r fs = phys.shearForce;
	fs          = fs - fs.cross(geom.orthonormal_axis) - fs.cross(geom.twist_axis);
	fs -= phys.ks * geom.shearInc;
	const Real maxFs = fn.squaredNorm() * math::pow2(phys.tangensOfFrictionAngle);
	const Real fs2   = fs.squaredNorm();
	const bool trackEnergy = scene->trackEnergy;
	if (fs2 > maxFs) {
		Real     ratio = std::sqrt(maxFs) / std::sqrt(fs2);
		Vector3r trial = fs;
		fs *= ratio;
		if (trackEnergy || traceEnergy) {
			Real dissip = slipWork(phys.ks, (trial - fs).dot(fs));
			if (traceEnergy) {
#pragma omp atomic
				plasticDissipationValue += dissip;
			}
			if (trackEnergy) addPlastDissip(*scene, dissip);
		}
	}
	phys.normalForce = fn;
	phys.shearForce  = fs;
	if (trackEnergy) addElastPotential(*scene, phys.kn, phys.ks, fn.squaredNorm(), fs.squaredNorm());
	// force on #1; #2 gets the opposite
	const Vector3r f = -fn - fs;
	Vector3r       t1, t2;
	if (sphericalBodies) {
		const Vector3r c = n.cross(f);
		t1               = (geom.refR1 - Real(0.5) * un) * c;
		t2               = (geom.refR2 - Real(0.5) * un) * c;
	} else {
		t1 = (geom.contactPoint - *pos1).cross(f);
		t2 = -(geom.contactPoint - *pos2).cross(f);
	}
	force[id1] += f;
	force[id2] -= f;
	torque[id1] += t1;
	torque[id2] += t2;
	return true;
}

bool Law2_ScGeom_FrictPhys_CundallStrack::go(IGeom& ig, IPhys& ip, Interaction& I) {
	const Vector3r *pos1 = nullptr, *pos2 = nullptr;
	if (!sphericalBodies) pos1 = &(*scene->bodies)[I.id1]->state->pos, pos2 = &(*scene->bodies)[I.id2]->state->pos;
	auto& F = scene->forces;
	F.grow(I.id1), F.grow(I.id2);
	const int t = omp_get_thread_num();
	if (t) F.markUnsynced();  // (relaxed atomic; the InteractionLoop marks it after its parallel region anyway)
	return apply(static_cast<ScGeom&>(ig), static_cast<FrictPhys&>(ip), I.id1, I.id2, pos1, pos2, F.forceData(t), F.torqueData(t));
}

namespace {
	// Ig2_Sphere_Sphere_ScGeom on a real contact, then the law: the same operations as the two go() calls
	bool sphereKernelGeneral(IGeomFunctor& ig2, LawFunctor& law, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& ig,
	                         IPhys& ip) {
		ScGeom& g = static_cast<ScGeom&>(ig);
		const LawFunctor::PosRad &p1 = a.pr[id1], &p2 = a.pr[id2];
		const LawFunctor::VelAng &v1 = a.va[id1], &v2 = a.va[id2];
		Ig2_Sphere_Sphere_ScGeom::updateSpheres(g, p1.rad, p2.rad, KinRef(p1.pos, v1.vel, v1.angVel), KinRef(p2.pos, v2.vel, v2.angVel), Vector3r::Zero(), false, a.dt,
		                                        static_cast<Ig2_Sphere_Sphere_ScGeom&>(ig2).avoidGranularRatcheting);
		return static_cast<Law2_ScGeom_FrictPhys_CundallStrack&>(law).apply(g, static_cast<FrictPhys&>(ip), id1, id2, &p1.pos, &p2.pos, a.force,
		                                                                    a.torque);
	}
	// Three components in scalars (the vectors of the common case below: Eigen keeps a Vector3r as a pair plus a
	// single in SSE registers, and each cross product then costs about three times its nine operations in shuffles)
	struct S3 {
		Real x, y, z;
		S3() = default;
		S3(Real a, Real b, Real c) : x(a), y(b), z(c) { }
		explicit S3(const Vector3r& v) : x(v[0]), y(v[1]), z(v[2]) { }
		void put(Vector3r& v) const { v[0] = x, v[1] = y, v[2] = z; }
	};
	YADE_ALWAYS_INLINE S3 operator+(const S3& a, const S3& b) { return { a.x + b.x, a.y + b.y, a.z + b.z }; }
	YADE_ALWAYS_INLINE S3 operator-(const S3& a, const S3& b) { return { a.x - b.x, a.y - b.y, a.z - b.z }; }
	YADE_ALWAYS_INLINE S3 operator-(const S3& a) { return { -a.x, -a.y, -a.z }; }
	YADE_ALWAYS_INLINE S3 operator*(Real k, const S3& a) { return { k * a.x, k * a.y, k * a.z }; }
	YADE_ALWAYS_INLINE S3 operator*(const S3& a, Real k) { return { a.x * k, a.y * k, a.z * k }; }
	YADE_ALWAYS_INLINE S3 operator/(const S3& a, Real k) { return { a.x / k, a.y / k, a.z / k }; }
	// (Eigen's order of operations: cross products as in Eigen's cross(); a dot product of 3-vectors is summed left to
	// right where Eigen vectorises Real (one packet of two, then the third), else as Eigen sums it unvectorised,
	// x + (y + z): taken from Eigen itself)
	YADE_ALWAYS_INLINE Real dot(const S3& a, const S3& b) {
		if constexpr (Eigen::internal::packet_traits<Real>::Vectorizable) return a.x * b.x + a.y * b.y + a.z * b.z;
		else return Vector3r(a.x, a.y, a.z).dot(Vector3r(b.x, b.y, b.z));
	}
	YADE_ALWAYS_INLINE S3   cross(const S3& a, const S3& b) { return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x }; }
	YADE_ALWAYS_INLINE void addTo(Vector3r& v, const S3& a) { v[0] += a.x, v[1] += a.y, v[2] += a.z; }
	YADE_ALWAYS_INLINE void subFrom(Vector3r& v, const S3& a) { v[0] -= a.x, v[1] -= a.y, v[2] -= a.z; }

	// ScGeom::precompute of an existing contact with McNamara's relative velocity, in scalars: the rotations of the
	// contact plane and the shear increment, stored in g (as its normal n); r1, r2 the reference radii, v and w the
	// bodies' velocities and angular velocities
	struct Increments {
		S3 orth, twist, shearInc;
	};
	YADE_ALWAYS_INLINE Increments precomputePlain(ScGeom& g, const S3& n, Real un, Real r1, Real r2, const S3& v1, const S3& w1, const S3& v2, const S3& w2,
	                                              Real dt) {
		const S3   orth  = cross(S3(g.normal), n);
		const Real angle = dt * Real(0.5) * dot(n, w1 + w2);
		const S3   twist = angle * n;
		orth.put(g.orthonormal_axis), twist.put(g.twist_axis), n.put(g.normal);
		const Real alpha  = (r1 + r2) / (r1 + r2 - un);
		S3         relVel = alpha * (v2 - v1) - cross(r2 * w2 + r1 * w1, n);
		relVel            = relVel - dot(n, relVel) * n;
		const S3 shearInc = relVel * dt;
		shearInc.put(g.shearInc);
		return { orth, twist, shearInc };
	}
	// The law (Law2_ScGeom_FrictPhys_CundallStrack::apply, spherical bodies) in scalars, after a geometry update that
	// left normal n, penetration un, the rotations orth and twist, the shear increment and the reference radii r1, r2
	template <bool trackEnergy>
	YADE_ALWAYS_INLINE bool lawPlain(Law2_ScGeom_FrictPhys_CundallStrack& L, FrictPhys& phys, const S3& n, Real un, const S3& orth, const S3& twist,
	                                 const S3& shearInc, Real r1, Real r2, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2) {
		if (un < 0) return false;
		const S3 fn = phys.kn * std::max(un, Real(0)) * n;
		S3       fs(phys.shearForce);
		fs               = fs - cross(fs, orth) - cross(fs, twist);
		fs               = fs - phys.ks * shearInc;
		const Real maxFs = dot(fn, fn) * math::pow2(phys.tangensOfFrictionAngle);
		const Real fs2   = dot(fs, fs);
		if (fs2 > maxFs) {
			const S3 trial = fs;
			fs             = fs * (std::sqrt(maxFs) / std::sqrt(fs2));
			if (trackEnergy) addPlastDissip(*L.scene, slipWork(phys.ks, dot(trial - fs, fs)));
		}
		fn.put(phys.normalForce), fs.put(phys.shearForce);
		if (trackEnergy) addElastPotential(*L.scene, phys.kn, phys.ks, dot(fn, fn), dot(fs, fs));
		const S3 f = -fn - fs;
		const S3 c = cross(n, f);
		addTo(a.force[id1], f);
		subFrom(a.force[id2], f);
		addTo(a.torque[id1], (r1 - Real(0.5) * un) * c);
		addTo(a.torque[id2], (r2 - Real(0.5) * un) * c);
		return true;
	}
	// The common case (McNamara's relative velocity, spherical bodies, no energy traced by the law itself; with or
	// without O.trackEnergy): Ig2_Sphere_Sphere_ScGeom's updateSpheres and the law's apply() written out in scalars,
	// operation for operation (bit-identical results, energies included: the fast-path tests compare them with the
	// generic path); other settings take sphereKernelGeneral.
	// (one copy with the energies, one without: the test costs nothing in the copy without them)
	template <bool trackEnergy>
	YADE_ALWAYS_INLINE bool sphereKernelPlain(Law2_ScGeom_FrictPhys_CundallStrack& L, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2,
	                                          IGeom& ig, IPhys& ip) {
		ScGeom&                   g = static_cast<ScGeom&>(ig);
		FrictPhys&                phys = static_cast<FrictPhys&>(ip);
		const LawFunctor::PosRad &p1 = a.pr[id1], &p2 = a.pr[id2];
		const LawFunctor::VelAng &v1 = a.va[id1], &v2 = a.va[id2];
		const Real                r1 = p1.rad, r2 = p2.rad, dt = a.dt;
		const S3                  x1(p1.pos), w1(v1.angVel), w2(v2.angVel);
		// geometry (Ig2_Sphere_Sphere_ScGeom::updateSpheres and ScGeom::precompute, an existing contact)
		S3         n    = (S3(p2.pos) + S3(0, 0, 0)) - x1;  // (the Ig2's zero shift added too: the same sign of a zero)
		const Real dist = std::sqrt(dot(n, n));
		n               = n / dist;
		const Real un   = r1 + r2 - dist;
		(x1 + (r1 - Real(0.5) * un) * n).put(g.contactPoint);
		g.penetrationDepth = un;
		g.refR1 = r1, g.refR2 = r2;
		const Increments d = precomputePlain(g, n, un, r1, r2, S3(v1.vel), w1, S3(v2.vel), w2, dt);
		return lawPlain<trackEnergy>(L, phys, n, un, d.orth, d.twist, d.shearInc, r1, r2, a, id1, id2);
	}
	// the kernel for any settings (what sphereContactKernel names; the loop runs stepKernel's choice)
	bool sphereKernel(IGeomFunctor& ig2, LawFunctor& law, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& ig, IPhys& ip) {
		auto& L = static_cast<Law2_ScGeom_FrictPhys_CundallStrack&>(law);
		if (!static_cast<Ig2_Sphere_Sphere_ScGeom&>(ig2).avoidGranularRatcheting || !L.sphericalBodies || L.traceEnergy || L.neverErase)
			return sphereKernelGeneral(ig2, law, a, id1, id2, ig, ip);
		return L.scene->trackEnergy ? sphereKernelPlain<true>(L, a, id1, id2, ig, ip) : sphereKernelPlain<false>(L, a, id1, id2, ig, ip);
	}
	// the common case for a step whose settings are known to allow it (stepKernel), with and without the energies
	template <bool trackEnergy>
	bool sphereKernelStep(IGeomFunctor&, LawFunctor& law, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& ig, IPhys& ip) {
		return sphereKernelPlain<trackEnergy>(static_cast<Law2_ScGeom_FrictPhys_CundallStrack&>(law), a, id1, id2, ig, ip);
	}
#if defined(YADE_AVX2_CLONES)
	template <bool trackEnergy>
	YADE_TARGET_AVX2 bool sphereKernelStepAvx2(IGeomFunctor&, LawFunctor& law, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2,
	                                           IGeom& ig, IPhys& ip) {
		return sphereKernelPlain<trackEnergy>(static_cast<Law2_ScGeom_FrictPhys_CundallStrack&>(law), a, id1, id2, ig, ip);
	}
#endif
	// Ig2_Wall_Sphere_ScGeom::update on a real contact (noRatch) and the law in scalars, operation for operation as
	// the Eigen code of wallKernel (the fast-path tests compare them); the wall (#1) from its objects
	template <bool trackEnergy>
	YADE_ALWAYS_INLINE bool wallKernelPlain(IGeomFunctor& ig2, LawFunctor& law, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2,
	                                        IGeom& ig, IPhys& ip) {
		ScGeom&                   g    = static_cast<ScGeom&>(ig);
		FrictPhys&                phys = static_cast<FrictPhys&>(ip);
		const Body&               wb   = *a.bodies[id1];
		const Wall&               w    = static_cast<const Wall&>(*wb.shape);
		const State&              s1   = *wb.state;
		const LawFunctor::PosRad& p2   = a.pr[id2];
		const LawFunctor::VelAng& v2   = a.va[id2];
		const Real                r = p2.rad, dt = a.dt;
		const int                 ax   = w.axis;
		const Real                dist = p2.pos[ax] - s1.pos[ax];
		const Real                side = w.sense == 0 ? (g.normal[ax] >= 0 ? Real(1) : Real(-1)) : Real(w.sense);  // (an existing contact)
		const S3                  n(ax == 0 ? side : Real(0), ax == 1 ? side : Real(0), ax == 2 ? side : Real(0));
		const Real                un = r - side * dist;
		g.penetrationDepth           = un;
		((S3(p2.pos) + S3(0, 0, 0)) - (r - Real(0.5) * un) * n).put(g.contactPoint);
		const Real r1 = static_cast<const Ig2_Wall_Sphere_ScGeom&>(ig2).hertzian ? Real(1e8) * r : r;
		g.refR1 = r1, g.refR2 = r;
		const Increments d = precomputePlain(g, n, un, r1, r, S3(s1.vel), S3(s1.angVel), S3(v2.vel), S3(v2.angVel), dt);
		return lawPlain<trackEnergy>(static_cast<Law2_ScGeom_FrictPhys_CundallStrack&>(law), phys, n, un, d.orth, d.twist, d.shearInc, r1, r, a, id1, id2);
	}
	template <bool trackEnergy>
	bool wallKernelStep(IGeomFunctor& ig2, LawFunctor& law, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& ig, IPhys& ip) {
		return wallKernelPlain<trackEnergy>(ig2, law, a, id1, id2, ig, ip);
	}
#if defined(YADE_AVX2_CLONES)
	template <bool trackEnergy>
	YADE_TARGET_AVX2 bool wallKernelStepAvx2(IGeomFunctor& ig2, LawFunctor& law, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2,
	                                         IGeom& ig, IPhys& ip) {
		return wallKernelPlain<trackEnergy>(ig2, law, a, id1, id2, ig, ip);
	}
#endif
	// Ig2_Wall_Sphere_ScGeom on a real contact, then the law; the wall (#1) from its objects (a few bodies: in cache)
	bool wallKernel(IGeomFunctor& ig2, LawFunctor& law, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& ig, IPhys& ip) {
		ScGeom&                   g  = static_cast<ScGeom&>(ig);
		const Body&               wb = *a.bodies[id1];
		const Wall&               w  = static_cast<const Wall&>(*wb.shape);
		const State&              s1 = *wb.state;
		const LawFunctor::PosRad& p2 = a.pr[id2];
		const LawFunctor::VelAng& v2 = a.va[id2];
		const Real                dist = p2.pos[w.axis] - s1.pos[w.axis];
		static_cast<const Ig2_Wall_Sphere_ScGeom&>(ig2).update(g, w, p2.rad, dist, KinRef(s1), KinRef(p2.pos, v2.vel, v2.angVel), Vector3r::Zero(), false, a.dt);
		return static_cast<Law2_ScGeom_FrictPhys_CundallStrack&>(law).apply(g, static_cast<FrictPhys&>(ip), id1, id2, &s1.pos, &p2.pos, a.force,
		                                                                    a.torque);
	}
}

void Law2_ScGeom_FrictPhys_CundallStrack::packContact(Interaction& I) const {
	// (aligned to a cache line: the kernel reads and writes the whole pair, 232 bytes, i.e. four lines)
	struct alignas(64) Pair {
		ScGeom    g;
		FrictPhys p;
	};
	if (I.geom.use_count() != 1 || I.phys.use_count() != 1 || &I.geom->classInfo() != &ScGeom::staticClassInfo() ||
	    &I.phys->classInfo() != &FrictPhys::staticClassInfo())
		return;
	auto pair = std::make_shared<Pair>(Pair { static_cast<const ScGeom&>(*I.geom), static_cast<const FrictPhys&>(*I.phys) });
	I.geom    = std::shared_ptr<IGeom>(pair, &pair->g);
	I.phys    = std::shared_ptr<IPhys>(pair, &pair->p);
}

LawFunctor::SphereContactKernel Law2_ScGeom_FrictPhys_CundallStrack::sphereContactKernel(const IGeomFunctor& ig2, const IGeom& g, const IPhys& p) const {
	if (&g.classInfo() != &ScGeom::staticClassInfo() || &p.classInfo() != &FrictPhys::staticClassInfo()) return nullptr;
	if (&ig2.classInfo() == &Ig2_Sphere_Sphere_ScGeom::staticClassInfo()) return &sphereKernel;  // (stepKernel picks the copy to run)
	if (&ig2.classInfo() == &Ig2_Wall_Sphere_ScGeom::staticClassInfo()) return &wallKernel;
	return nullptr;
}

LawFunctor::SphereContactKernel Law2_ScGeom_FrictPhys_CundallStrack::stepKernel(SphereContactKernel k, const IGeomFunctor& ig2) const {
	// (the tests of sphereKernel, made once per step instead of once per contact; the AVX2 copies where they run)
	const bool energy = scene && scene->trackEnergy;
	bool       avx2   = false;
#if defined(YADE_AVX2_CLONES)
	avx2 = useAvx2();
#endif
	if (k == &wallKernel) {
		if (!static_cast<const Ig2_Wall_Sphere_ScGeom&>(ig2).noRatch || !sphericalBodies || traceEnergy || neverErase) return k;
#if defined(YADE_AVX2_CLONES)
		if (avx2) return energy ? &wallKernelStepAvx2<true> : &wallKernelStepAvx2<false>;
#endif
		return energy ? &wallKernelStep<true> : &wallKernelStep<false>;
	}
	if (k != &sphereKernel) return k;
	if (!static_cast<const Ig2_Sphere_Sphere_ScGeom&>(ig2).avoidGranularRatcheting || !sphericalBodies || traceEnergy || neverErase)
		return &sphereKernelGeneral;
#if defined(YADE_AVX2_CLONES)
	if (avx2) return energy ? &sphereKernelStepAvx2<true> : &sphereKernelStepAvx2<false>;
#endif
	return energy ? &sphereKernelStep<true> : &sphereKernelStep<false>;
}

Real Law2_ScGeom_FrictPhys_CundallStrack::elasticEnergy() const {
	Real e = 0;
	for (auto& I : *scene->interactions) {
		if (!I->isReal()) continue;
		auto* p = dynamic_cast<FrictPhys*>(I->phys.get());
		if (!p) continue;
		e += Real(0.5) * (p->kn > 0 ? p->normalForce.squaredNorm() / p->kn : 0) + Real(0.5) * (p->ks > 0 ? p->shearForce.squaredNorm() / p->ks : 0);
	}
	return e;
}

}  // namespace yade
