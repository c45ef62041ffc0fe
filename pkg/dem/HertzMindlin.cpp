#include "pkg/dem/HertzMindlin.hpp"
#include "pkg/dem/FusedContact.hpp"
#include "core/Exceptions.hpp"
#include "core/Scene.hpp"
#include "pkg/dem/Materials.hpp"

#include <cmath>
#include <omp.h>
#include <sstream>

namespace yade {

YADE_PLUGIN(MindlinPhys)
YADE_PLUGIN(Ip2_FrictMat_FrictMat_MindlinPhys)
YADE_PLUGIN(Law2_ScGeom_MindlinPhys_Mindlin)
YADE_PLUGIN(Law2_ScGeom_MindlinPhys_MindlinDeresiewitz)
YADE_PLUGIN(Law2_ScGeom_MindlinPhys_HertzWithLinearShear)

namespace {
	const char* const IP2 = "Ip2_FrictMat_FrictMat_MindlinPhys";

	std::string num(Real v) {
		std::ostringstream o;
		o.precision(17);
		o << v;
		return o.str();
	}
	std::string materialName(const Material& m) {
		std::string s = m.getClassName();
		if (m.id >= 0) s += " #" + std::to_string(m.id);
		if (!m.label.empty()) s += " '" + m.label + "'";
		return s;
	}
	// the documented ranges of what the Hertz-Mindlin formulas take from a material
	void checkMaterial(const FrictMat& m) {
		if (!(m.young > 0) || !math::isfinite(m.young))
			throw ValueError(std::string(IP2) + ": FrictMat.young must be positive and finite (got " + num(m.young) + " in " + materialName(m) + ").");
		if (!(m.poisson > -1 && m.poisson <= Real(0.5)))
			throw ValueError(std::string(IP2) + ": FrictMat.poisson must be in (-1, 0.5] (got " + num(m.poisson) + " in " + materialName(m) + ").");
		if (!(m.frictionAngle >= 0 && m.frictionAngle < math::pi / 2))
			throw ValueError(std::string(IP2) + ": FrictMat.frictionAngle must be in [0, pi/2) (got " + num(m.frictionAngle) + " in " + materialName(m) + ").");
	}
	// a MatchMaker's value for the pair of materials, checked against its range
	Real matched(const MatchMaker& mm, const char* attr, const FrictMat& m1, const FrictMat& m2, bool restitution) {
		const Real v = mm(m1.id, m2.id);
		if (restitution ? !(v > 0 && v <= 1) : !(v >= 0 && math::isfinite(v)))
			throw ValueError(std::string(IP2) + "." + attr + " must be " + (restitution ? "in (0, 1]" : "non-negative and finite") + " (got " + num(v) +
			                 " for the materials " + materialName(m1) + " and " + materialName(m2) + ").");
		return v;
	}
	// the effective mass of the pair for the dampers: m1 m2/(m1+m2), a body that does not move counting as infinite
	Real effectiveMass(const Body& b1, const Body& b2) {
		const bool d1 = b1.isDynamic(), d2 = b2.isDynamic();
		const Real m1 = b1.state->mass, m2 = b2.state->mass;
		if (d1 && d2) return m1 + m2 > 0 ? m1 * m2 / (m1 + m2) : Real(0);
		if (d1) return m1;
		if (d2) return m2;
		return 0;
	}
	// the energies under O.trackEnergy, by their names (a slot per thread, as pkg/dem/FrictPhys.cpp)
	__attribute__((tls_model("initial-exec"))) thread_local EnergyTracker::Slot elastSlot, plastSlot;
	void addElastic(Scene& sc, Real e) { sc.energy->addDeferrable("elastPotential", e, true, elastSlot); }
	void addPlastic(Scene& sc, Real e) { sc.energy->addDeferrable("plastDissip", e, false, plastSlot); }

	// the force buffers of this thread, grown to both ids
	struct Buffers {
		Vector3r *force, *torque;
	};
	Buffers buffers(Scene& sc, const Interaction& I) {
		auto& F = sc.forces;
		F.grow(I.id1), F.grow(I.id2);
		const int t = omp_get_thread_num();
		if (t) F.markUnsynced();
		return { F.forceData(t), F.torqueData(t) };
	}
	// f1 on #1 and -f1 on #2, with their torques about the centres (branch vectors from the contact point) plus the
	// moment m2 on #2 and -m2 on #1
	void applyForces(const Buffers& B, Body::id_t id1, Body::id_t id2, const ScGeom& g, const State& s1, const State& s2, const S3& f1, const S3* m2 = nullptr) {
		const hm::Torques<Real> t = hm::branchTorques(f1, S3(g.contactPoint), S3(s1.pos), S3(s2.pos));
		addTo(B.force[id1], f1);
		subFrom(B.force[id2], f1);
		addTo(B.torque[id1], t.t1);
		addTo(B.torque[id2], t.t2);
		if (m2) {
			subFrom(B.torque[id1], *m2);
			addTo(B.torque[id2], *m2);
		}
	}
	S3 tangential(const Vector3r& v, const Vector3r& n) { return S3(v - n.dot(v) * n); }
}

// ---------------- Ip2 ----------------
void Ip2_FrictMat_FrictMat_MindlinPhys::postLoad(const std::string&) {
	const std::pair<const char*, Real> attrs[] = { { "gamma", gamma }, { "eta", eta }, { "krot", krot }, { "ktwist", ktwist } };
	for (const auto& a : attrs)
		if (!(a.second >= 0 && math::isfinite(a.second)))
			throw ValueError(std::string(IP2) + "." + a.first + " must be non-negative and finite (got " + num(a.second) + ").");
}

void Ip2_FrictMat_FrictMat_MindlinPhys::go(const std::shared_ptr<Material>& b1, const std::shared_ptr<Material>& b2, Interaction& I) {
	if (I.phys) return;
	postLoad("");  // (attributes set in the constructor or loaded are checked here too)
	const FrictMat& m1 = static_cast<const FrictMat&>(*b1);
	const FrictMat& m2 = static_cast<const FrictMat&>(*b2);
	checkMaterial(m1), checkMaterial(m2);
	auto* geom = dynamic_cast<GenericSpheresContact*>(I.geom.get());
	if (!geom) throw std::runtime_error(std::string(IP2) + " needs a GenericSpheresContact geometry (ScGeom), not " + I.geom->getClassName() + ".");
	const Real R1 = geom->refR1 > 0 ? geom->refR1 : geom->refR2, R2 = geom->refR2 > 0 ? geom->refR2 : geom->refR1;
	if (!(R1 > 0 && R2 > 0))
		throw std::runtime_error(std::string(IP2) + ": the contact geometry has no positive reference radius (refR1=" + num(geom->refR1) + ", refR2=" +
		                         num(geom->refR2) + ").");
	if (en && betan) throw ValueError(std::string(IP2) + ": en and betan cannot both be given (the normal damping is set by one of them).");
	if (es && betas) throw ValueError(std::string(IP2) + ": es and betas cannot both be given (the shear damping is set by one of them).");

	auto       p     = std::make_shared<MindlinPhys>();
	const Real Estar = hm::effectiveYoung(m1.young, m1.poisson, m2.young, m2.poisson);
	const Real Gstar = hm::effectiveShear(m1.young, m1.poisson, m2.young, m2.poisson);
	const Real Rstar = hm::effectiveRadius(R1, R2);
	p->kno           = hm::hertzKno(Estar, Rstar);
	p->kso           = hm::mindlinKso(Gstar, Rstar);
	const Real phi   = frictAngle ? (*frictAngle)(m1.id, m2.id, m1.frictionAngle, m2.frictionAngle) : std::min(m1.frictionAngle, m2.frictionAngle);
	if (!(phi >= 0 && phi < math::pi / 2))
		throw ValueError(std::string(IP2) + ".frictAngle must give an angle in [0, pi/2) (got " + num(phi) + " for the materials " + materialName(m1) + " and " +
		                 materialName(m2) + ").");
	p->tangensOfFrictionAngle = math::tan(phi);
	p->kr                     = krot;
	p->ktw                    = ktwist;
	p->maxBendPl              = eta * std::min(R1, R2);
	p->adhesionForce          = hm::dmtAdhesion(gamma, Rstar);
	if (en) {
		// one coefficient α for both directions (e_s = e_n)
		const Real e = matched(*en, "en", m1, m2, true);
		if (betas) throw ValueError(std::string(IP2) + ": betas cannot be given with en (with en, the shear damping is that of the normal direction: es = en).");
		if (es && matched(*es, "es", m1, m2, true) != e)
			throw ValueError(std::string(IP2) + ": with en, es must be unset or equal to en (the documented en form damps both directions alike: es = en).");
		p->alpha = hm::alphaOf(hm::betaFromRestitution(e), p->kno);
		p->betan = p->betas = 0;
	} else {
		p->alpha = 0;
		p->betan = betan ? matched(*betan, "betan", m1, m2, false) : Real(0);
		p->betas = betas ? matched(*betas, "betas", m1, m2, false) : es ? hm::betaFromRestitution(matched(*es, "es", m1, m2, true)) : p->betan;
	}
	I.phys = p;
}

// ---------------- Law2_ScGeom_MindlinPhys_Mindlin ----------------
// The law's kernel description (pkg/dem/FusedContact.hpp): the formulas of yade::hm composed for one contact (apply(),
// which go() calls) or four (the batch kernel), the same load/compute/store/energies on both paths.
struct MindlinKernel {
	using Law  = Law2_ScGeom_MindlinPhys_Mindlin;
	using Phys = MindlinPhys;
	// (calcEnergy's sums and neverErase's kept contacts are apply()'s)
	static bool fusable(const Law& L) { return !L.calcEnergy && !L.neverErase; }
	// the rows: kn, normalForce, ks, shearForce, tangensOfFrictionAngle, kr, ktw, kno, kso, adhesionForce, alpha, betan,
	// betas, shearElastic, usElastic, usTotal, the flags isSliding, isAdhesive; then normalViscous, shearViscous (written
	// for a damped contact only), maxBendPl, momentBend, momentTwist (read and written with includeMoment only): an
	// undamped contact without moments takes six cache lines with its geometry (doc/laws-hertzmindlin.md)
	static Real*         base(MindlinPhys& p) { return &p.kn; }
	static constexpr int KN = 0, NF = YADE_ROW_OFFSET(MindlinPhys, kn, normalForce), KS = YADE_ROW_OFFSET(MindlinPhys, kn, ks),
	                     SF = YADE_ROW_OFFSET(MindlinPhys, kn, shearForce), TAN = YADE_ROW_OFFSET(MindlinPhys, kn, tangensOfFrictionAngle),
	                     KR = YADE_ROW_OFFSET(MindlinPhys, kn, kr), KTW = YADE_ROW_OFFSET(MindlinPhys, kn, ktw), KNO = YADE_ROW_OFFSET(MindlinPhys, kn, kno),
	                     KSO = YADE_ROW_OFFSET(MindlinPhys, kn, kso), ADH = YADE_ROW_OFFSET(MindlinPhys, kn, adhesionForce),
	                     ALPHA = YADE_ROW_OFFSET(MindlinPhys, kn, alpha), BETAN = YADE_ROW_OFFSET(MindlinPhys, kn, betan),
	                     BETAS = YADE_ROW_OFFSET(MindlinPhys, kn, betas), MAXBEND = YADE_ROW_OFFSET(MindlinPhys, kn, maxBendPl),
	                     SE = YADE_ROW_OFFSET(MindlinPhys, kn, shearElastic), NV = YADE_ROW_OFFSET(MindlinPhys, kn, normalViscous),
	                     SV = YADE_ROW_OFFSET(MindlinPhys, kn, shearViscous), USE = YADE_ROW_OFFSET(MindlinPhys, kn, usElastic),
	                     UST = YADE_ROW_OFFSET(MindlinPhys, kn, usTotal), MB = YADE_ROW_OFFSET(MindlinPhys, kn, momentBend),
	                     MT = YADE_ROW_OFFSET(MindlinPhys, kn, momentTwist);
	static constexpr int SLIDING = YADE_BYTE_OFFSET(MindlinPhys, kn, isSliding), ADHESIVE = YADE_BYTE_OFFSET(MindlinPhys, kn, isAdhesive);
	static constexpr int prefetchRows = UST + 4;  // (to the flags: the rows of every contact, over four cache lines)
	static_assert(NF == KN + 1 && KS == NF + 3 && SF == KS + 1 && TAN == SF + 3 && KR == TAN + 1 && KTW == KR + 1 && KNO == KTW + 1 && KSO == KNO + 1 &&
	                      ADH == KSO + 1 && ALPHA == ADH + 1 && BETAN == ALPHA + 1 && BETAS == BETAN + 1 && SE == BETAS + 1 && USE == SE + 3 && UST == USE + 3 &&
	                      SLIDING == int(sizeof(Real)) * (UST + 3) && ADHESIVE == SLIDING + 1 && NV == UST + 4 && SV == NV + 3 && MAXBEND == SV + 3 &&
	                      MB == MAXBEND + 1 && MT == MB + 3,
	              "MindlinPhys's rows: kn, normalForce, ks, shearForce, tangensOfFrictionAngle, kr, ktw, kno, kso, adhesionForce, alpha, betan, betas, "
	              "shearElastic, usElastic, usTotal, isSliding, isAdhesive, normalViscous, shearViscous, maxBendPl, momentBend, momentTwist");
	template <class T> struct In {
		T          tanPhi, kr, ktw, kno, kso, adhesionForce, alpha, betan, betas;
		T          mbar;  // the effective mass (bodies(): only where the contact is damped, else 0)
		V3<T>      shearElastic0, usElastic0, usTotal0;  // the previous step's
		Rows<T>    rows;  // (the moments' rows, read by compute with includeMoment)
	};
	template <class T> static YADE_ALWAYS_INLINE In<T> load(const Rows<T>& p) {
		In<T> in;
		p.get4(TAN, in.tanPhi, in.kr, in.ktw, in.kno);
		p.get4(KSO, in.kso, in.adhesionForce, in.alpha, in.betan);
		p.get4(BETAS, in.betas, in.shearElastic0.x, in.shearElastic0.y, in.shearElastic0.z);
		p.get4(USE, in.usElastic0.x, in.usElastic0.y, in.usElastic0.z, in.usTotal0.x);
		p.get4(USE + 2, in.usElastic0.z, in.usTotal0.x, in.usTotal0.y, in.usTotal0.z);
		in.mbar = splat<T>(0);
		in.rows = p;
		return in;
	}
	// whether the contact has dampers (alpha, betan or betas nonzero)
	template <class T> static YADE_ALWAYS_INLINE MaskOf<T> damped(const In<T>& in) {
		return MaskOf<T>((in.alpha != splat<T>(0)) | (in.betan != splat<T>(0)) | (in.betas != splat<T>(0)));
	}
	// The effective mass, read from the bodies only for a damped contact: without dampers it multiplies zero
	// coefficients (c_n = c_s = 0 for any finite m̄), so the results do not depend on it and the bodies are not read
	// (doc/laws-hertzmindlin.md)
	static YADE_ALWAYS_INLINE Real mass(const In<Real>& in, const Body& b1, const Body& b2) { return damped(in) ? effectiveMass(b1, b2) : Real(0); }
	template <class T>
	static YADE_ALWAYS_INLINE void bodies(In<T>& in, const FusedKernel::SphereArrays& a, const Body::id_t* id1, const Body::id_t* id2) {
		if constexpr (std::is_same_v<T, Real>) in.mbar = mass(in, *a.bodies[*id1], *a.bodies[*id2]);
		else {
			const auto d = damped(in);
			for (int k = 0; k < 4; k++)
				if (d[k]) in.mbar[k] = effectiveMass(*a.bodies[id1[k]], *a.bodies[id2[k]]);
		}
	}
	template <class T, class M> struct Out {
		hm::MindlinOut<T, M> m;
		hm::Moments<T, M>    mom;  // (includeMoment)
		V3<T>                vs, f, t1, t2;
		T                    un, dt, adhesion;
		M                    gone, adhesive, damped;
		bool                 moment;  // includeMoment
	};
	// the Hertz-Mindlin contact (hm::mindlinContact: the documented normal, shear and viscous forces, the Coulomb cut),
	// with includeMoment the rolling and twisting moments (hm::contactMoments); f the force on #1, t1 and t2 the torques
	// about the centres (branch vectors from the contact point) with the moments (#2 gets +moment, #1 the opposite)
	template <class T, class M> static YADE_ALWAYS_INLINE Out<T, M> compute(const Law& L, const In<T>& in, const ContactGeom<T>& g) {
		Out<T, M> o;
		o.gone   = g.un < splat<T>(0);
		o.moment = L.includeMoment;
		hm::MindlinIn<T> mi;
		mi.kno = in.kno, mi.kso = in.kso, mi.tanPhi = in.tanPhi, mi.alpha = in.alpha, mi.betan = in.betan, mi.betas = in.betas;
		mi.adhesion = L.includeAdhesion ? in.adhesionForce : splat<T>(0);
		mi.damped = o.damped = damped(in);
		mi.mbar = in.mbar, mi.un = g.un;
		mi.n = g.n, mi.orth = g.orth, mi.twist = g.twist, mi.shearInc = g.shearInc;
		mi.shearElastic0 = in.shearElastic0, mi.usElastic0 = in.usElastic0, mi.usTotal0 = in.usTotal0;
		// (hm::mindlinContact, the relative velocities computed only when a contact is damped)
		hm::mindlinElastic<T, M>(mi, o.m);
		if (hm::anyLane(o.damped)) {
			mi.dv = g.v2 - g.v1;
			mi.vs = hm::tangential(incidentVel(g, L.preventGranularRatcheting), g.n);
			hm::mindlinViscous<T, M>(mi, o.m);
			o.vs = mi.vs;
		} else hm::mindlinUndamped<T, M>(o.m), o.vs = V3<T>::zero();
		hm::mindlinTotal<T, M>(mi, o.m);
		o.f        = o.m.f1;
		o.adhesive = dot(o.m.normalForce, g.n) < splat<T>(0);
		o.un = g.un, o.dt = g.dt, o.adhesion = mi.adhesion;
		const hm::Torques<T> t = hm::branchTorques(o.f, g.contactPoint, g.x1, g.x2);
		if (o.moment) {
			V3<T> bend0, twist0;
			T     maxBendPl;
			in.rows.get4(MAXBEND, maxBendPl, bend0.x, bend0.y, bend0.z);
			in.rows.get4(MT - 1, bend0.z, twist0.x, twist0.y, twist0.z);
			o.mom = hm::contactMoments<T, M>(rotateToPlane(bend0, g.orth, g.twist), rotateToPlane(twist0, g.orth, g.twist), g.n, g.w2 - g.w1, g.dt,
			                                 in.kr, in.ktw, maxBendPl, o.m.nrm.fnHertz);
			const V3<T> m2 = o.mom.bend + o.mom.twist;
			o.t1 = t.t1 - m2, o.t2 = t.t2 + m2;
		} else o.t1 = t.t1, o.t2 = t.t2;
		return o;
	}
	template <class T, class M> static YADE_ALWAYS_INLINE void store(const Rows<T>& p, const In<T>& in, const Out<T, M>& o) {
		const hm::MindlinOut<T, M>& m = o.m;
		p.put4(KN, m.nrm.kn, m.normalForce.x, m.normalForce.y, m.normalForce.z);
		p.put4(KS, m.ks, m.shearForce.x, m.shearForce.y, m.shearForce.z);
		p.put4(BETAS, in.betas, m.shear.elastic.x, m.shear.elastic.y, m.shear.elastic.z);  // (betas written again: rows of four)
		p.put4(USE, m.usElastic.x, m.usElastic.y, m.usElastic.z, m.usTotal.x);
		p.put2(UST + 1, m.usTotal.y, m.usTotal.z);
		// the viscous forces of the damped contacts (an undamped contact's stay zero)
		if (hm::anyLane(o.damped)) {
			const auto put = [&](const Rows<Real>& r, int k) {
				const auto at = [k](const T& x) -> Real {
					if constexpr (std::is_same_v<T, Real>) return x;
					else return x[k];
				};
				r.put4(NV, at(m.visc.normal.x), at(m.visc.normal.y), at(m.visc.normal.z), at(m.visc.shear.x));
				r.put2(SV + 1, at(m.visc.shear.y), at(m.visc.shear.z));
			};
			if constexpr (std::is_same_v<T, Real>) put(p, 0);
			else
				for (int k = 0; k < 4; k++)
					if (o.damped[k]) put(Rows<Real> { p.p[k] }, k);
		}
		if (o.moment) {
			p.put4(MB, o.mom.bend.x, o.mom.bend.y, o.mom.bend.z, o.mom.twist.x);
			p.put2(MT + 1, o.mom.twist.y, o.mom.twist.z);
		}
		p.putFlag(SLIDING, m.shear.slide), p.putFlag(ADHESIVE, o.adhesive);
	}
	// the energies of a step: the slip's work (trial - cut)·cut/ks, the dampers' -(f·v) Δt, the shear spring's
	// |shearElastic|²/(2 ks)
	template <class T, class M> static YADE_ALWAYS_INLINE T slipWork(const Out<T, M>& o) {
		return laneSelect(o.m.shear.slide, hm::slipWork(o.m.ks, o.m.shear.trial, o.m.shear.elastic), splat<T>(0));
	}
	template <class T, class M> static YADE_ALWAYS_INLINE T normalDamping(const Out<T, M>& o) { return -o.m.visc.fnv * o.m.visc.vn * o.dt; }
	template <class T, class M> static YADE_ALWAYS_INLINE T shearDamping(const Out<T, M>& o) { return -dot(o.m.visc.shear, o.vs) * o.dt; }
	template <class T, class M> static YADE_ALWAYS_INLINE T shearElasticEnergy(const Out<T, M>& o) {
		return hm::springEnergy(o.m.ks, dot(o.m.shear.elastic, o.m.shear.elastic));
	}
	// under O.trackEnergy: the elastic potential (Hertz with DMT's adhesion, the shear spring, with includeMoment the
	// rotational springs), the plastic dissipation (slip, plastic bending), the dampers' dissipation (damped contacts)
	static constexpr EnergyTerm energyTerms[] = { { "elastPotential", true }, { "plastDissip", false }, { "viscDamp", false } };
	template <class T, class M> static YADE_ALWAYS_INLINE void energies(const In<T>& in, const Out<T, M>& o, T* v, M* has) {
		const T normal = hm::normalElasticEnergy(in.kno, o.un, o.m.nrm.sqrtUn, o.adhesion);
		T       plastic = splat<T>(0);
		if (o.moment) {
			const T rot = hm::springEnergy(in.kr, dot(o.mom.bend, o.mom.bend)) + hm::springEnergy(in.ktw, dot(o.mom.twist, o.mom.twist));
			v[0]        = (rot + normal) + shearElasticEnergy(o);
			plastic     = laneSelect(o.mom.plastic, hm::slipWork(in.kr, o.mom.bendTrial, o.mom.bend), splat<T>(0));
		} else v[0] = normal + shearElasticEnergy(o);
		has[0] = allLanes<M>();
		v[1]   = slipWork(o) + plastic;
		has[1] = M(o.m.shear.slide | (plastic != splat<T>(0)));
		v[2]   = normalDamping(o) + shearDamping(o);
		has[2] = o.damped;
	}
};
YADE_FUSED_KERNEL(fused::SphereSphere, MindlinKernel)
YADE_FUSED_KERNEL(fused::WallSphere, MindlinKernel)

bool Law2_ScGeom_MindlinPhys_Mindlin::go(IGeom& ig, IPhys& ip, Interaction& I) {
	const Buffers    B = buffers(*scene, I);
	const ImageState image2(*scene, I, *(*scene->bodies)[I.id2]->state);  // (#2's image in a periodic cell)
	return apply(static_cast<ScGeom&>(ig), static_cast<MindlinPhys&>(ip), I.id1, I.id2, *(*scene->bodies)[I.id1], *(*scene->bodies)[I.id2], B.force, B.torque,
	             &image2.get());
}

// The law on one contact: the kernel's load/compute/store/energies on the objects, and what the kernels leave to it
// (a contact kept apart with neverErase, calcEnergy's sums)
bool Law2_ScGeom_MindlinPhys_Mindlin::apply(ScGeom& g, MindlinPhys& p, Body::id_t id1, Body::id_t id2, const Body& b1, const Body& b2, Vector3r* force,
                                            Vector3r* torque, const State* state2) {
	using K       = MindlinKernel;
	const Real un = g.penetrationDepth;
	if (un < 0) {
		if (!neverErase) return false;
		p.normalForce = p.shearForce = p.shearElastic = p.normalViscous = p.shearViscous = p.usElastic = p.momentBend = p.momentTwist = Vector3r::Zero();
		p.kn = p.ks = 0;
		p.isSliding = p.isAdhesive = false;
		return true;
	}
	Scene&                  sc = *scene;
	const ContactGeom<Real> c  = contactGeomOf(g, KinRef(*b1.state), KinRef(state2 ? *state2 : *b2.state), Vector3r::Zero(), sc.dt);
	const Rows<Real>        rows { K::base(p) };
	K::In<Real>             in = K::load(rows);
	in.mbar                    = K::mass(in, b1, b2);
	const auto o               = K::compute<Real, bool>(*this, in, c);
	K::store(rows, in, o);
	if (sc.trackEnergy) EnergySlots<K>::add(sc, in, o);
	if (calcEnergy) {
		const Real slip = K::slipWork(o), normDamp = K::normalDamping(o), shearDamp = K::shearDamping(o), shearE = K::shearElasticEnergy(o);
		p.radius        = math::sqrt(hm::effectiveRadius(g.refR1, g.refR2) * un);
		math::atomicAdd(frictionDissipation, slip);
		math::atomicAdd(normDampDissip, normDamp);
		math::atomicAdd(shearDampDissip, shearDamp);
#pragma omp critical(yadeMindlinShearEnergy)
		{
			if (shearEnergyIter != sc.iter) shearEnergy = 0, shearEnergyIter = sc.iter;
			shearEnergy += shearE;
		}
	}
	// (the fused kernels' order: force on #1, on #2, torques)
	addTo(force[id1], o.f);
	subFrom(force[id2], o.f);
	addTo(torque[id1], o.t1);
	addTo(torque[id2], o.t2);
	return true;
}

namespace {
	template <class F> void forMindlinContacts(Scene* sc, F f) {
		if (!sc) return;
		for (const auto& I : *sc->interactions) {
			if (!I->isReal()) continue;
			const auto* p = dynamic_cast<const MindlinPhys*>(I->phys.get());
			const auto* g = dynamic_cast<const ScGeom*>(I->geom.get());
			if (p && g) f(*g, *p);
		}
	}
}

Real Law2_ScGeom_MindlinPhys_Mindlin::normElastEnergy() const {
	Real e = 0;
	forMindlinContacts(scene, [&](const ScGeom& g, const MindlinPhys& p) {
		const Real u = std::max(g.penetrationDepth, Real(0));
		e += hm::normalElasticEnergy(p.kno, u, math::sqrt(u), includeAdhesion ? p.adhesionForce : Real(0));
	});
	return e;
}
Real Law2_ScGeom_MindlinPhys_Mindlin::contactsAdhesive() const {
	Real n = 0;
	forMindlinContacts(scene, [&](const ScGeom&, const MindlinPhys& p) { n += p.isAdhesive ? 1 : 0; });
	return n;
}
Real Law2_ScGeom_MindlinPhys_Mindlin::ratioSlidingContacts() const {
	Real n = 0, s = 0;
	forMindlinContacts(scene, [&](const ScGeom&, const MindlinPhys& p) { n += 1, s += p.isSliding ? 1 : 0; });
	return n > 0 ? s / n : Real(0);
}

// ---------------- Law2_ScGeom_MindlinPhys_HertzWithLinearShear ----------------
void Law2_ScGeom_MindlinPhys_HertzWithLinearShear::postLoad(const std::string&) {
	if (nonLin < 0 || nonLin > 3) {
		const int bad = nonLin;
		nonLin        = 0;
		throw ValueError("Law2_ScGeom_MindlinPhys_HertzWithLinearShear.nonLin must be 0, 1, 2 or 3 (got " + std::to_string(bad) + ").");
	}
}

bool Law2_ScGeom_MindlinPhys_HertzWithLinearShear::go(IGeom& ig, IPhys& ip, Interaction& I) {
	ScGeom&      g  = static_cast<ScGeom&>(ig);
	MindlinPhys& p  = static_cast<MindlinPhys&>(ip);
	const Real   un = g.penetrationDepth;
	if (un < 0) {
		if (!neverErase) return false;
		p.normalForce = p.shearForce = p.shearElastic = p.usElastic = Vector3r::Zero();
		p.kn = p.ks = 0;
		p.isSliding = false;
		return true;
	}
	Scene&           sc = *scene;
	const ImageState image2(sc, I, *(*sc.bodies)[I.id2]->state);  // (#2's image in a periodic cell)
	const State &    s1 = *(*sc.bodies)[I.id1]->state, &s2 = image2.get();
	// nonLin 3: the shear increment from McNamara's relative velocity, whatever the Ig2 used
	const S3 shearInc = nonLin > 2 ? tangential(g.getIncidentVel(KinRef(s1), KinRef(s2), Vector3r::Zero(), true), g.normal) * sc.dt : S3(g.shearInc);
	const hm::LinearShearOut<Real, bool> o = hm::hertzLinearShear(p.kno, p.kso, p.tangensOfFrictionAngle, un, S3(g.normal), S3(g.orthonormal_axis),
	                                                              S3(g.twist_axis), shearInc, S3(p.shearElastic), S3(p.usElastic), nonLin);
	p.kn = o.nrm.kn, p.ks = o.ks;
	o.normalForce.put(p.normalForce), o.shear.elastic.put(p.shearElastic), o.shear.elastic.put(p.shearForce), o.usElastic.put(p.usElastic);
	p.isSliding = o.shear.slide;
	applyForces(buffers(sc, I), I.id1, I.id2, g, s1, s2, o.f1);
	if (sc.trackEnergy) {
		addElastic(sc, hm::normalElasticEnergy(p.kno, un, o.nrm.sqrtUn, Real(0)) + hm::springEnergy(o.ks, dot(o.shear.elastic, o.shear.elastic)));
		if (o.shear.slide) addPlastic(sc, hm::slipWork(o.ks, o.shear.trial, o.shear.elastic));
	}
	return true;
}

// ---------------- Law2_ScGeom_MindlinPhys_MindlinDeresiewitz ----------------
// Mindlin and Deresiewicz's partial slip in the incremental form of [Thornton1991] (see hm:: in the header and
// doc/laws-hertzmindlin.md): the history along one loading axis in the contact plane (mdAxis), with the turning
// points T* (mdTurn[0]) and T** (mdTurn[1]) and the branch (mdBranch: 0 loading, 1 unloading, 2 reloading)
bool Law2_ScGeom_MindlinPhys_MindlinDeresiewitz::go(IGeom& ig, IPhys& ip, Interaction& I) {
	ScGeom&      g  = static_cast<ScGeom&>(ig);
	MindlinPhys& p  = static_cast<MindlinPhys&>(ip);
	const Real   un = g.penetrationDepth;
	if (un < 0) {
		if (!neverErase) return false;
		p.normalForce = p.shearForce = p.shearElastic = p.mdAxis = Vector3r::Zero();
		p.mdTurn = Vector2r::Zero(), p.mdBranch = 0;
		p.kn = p.ks = 0;
		p.isSliding = false;
		return true;
	}
	Scene&                  sc  = *scene;
	const ImageState        image2(sc, I, *(*sc.bodies)[I.id2]->state);  // (#2's image in a periodic cell)
	const State &           s1 = *(*sc.bodies)[I.id1]->state, &s2 = image2.get();
	const hm::Normal<Real>  nrm = hm::hertzNormal(p.kno, un, Real(0));
	const S3                n(g.normal), orth(g.orthonormal_axis), twist(g.twist_axis), du(g.shearInc);
	// (dN: the normal force's change since the previous step; none at the contact's first step, where the force
	// comes from zero and Thornton's terms, written for small changes, would slip the contact fully at once)
	const Real Nprev = p.normalForce.norm();
	const Real N = nrm.fnHertz, dN = Nprev > 0 ? N - Nprev : Real(0), mu = p.tangensOfFrictionAngle;
	const Real              k0 = hm::mindlinKs(p.kso, nrm.sqrtUn);
	const S3                T0 = rotateToPlane(S3(p.shearForce), orth, twist);
	S3                      e  = rotateToPlane(S3(p.mdAxis), orth, twist);
	e                          = e - dot(e, n) * n;
	Real       Tstar = p.mdTurn[0], Tss = p.mdTurn[1];
	int        branch = p.mdBranch;
	const Real e2     = dot(e, e);
	if (e2 > 0) e = e / math::sqrt(e2);
	else if (dot(du, du) > 0) e = -du / math::sqrt(dot(du, du)), branch = 0;
	Real       Tpar  = dot(T0, e);
	const S3   Tperp = T0 - Tpar * e;
	Real       ds    = -dot(du, e);  // (the increment of T along e that a no-slip spring would give, over k0)
	const S3   duPerp = du + ds * e;
	// the branch: a reversal turns loading into unloading (from T*), unloading into reloading (from T**), reloading
	// into unloading again (a new T*); a reversal at T ≤ 0 on the loading branch is a new loading the other way
	if (branch == 0 && ds < 0) {
		if (Tpar > 0) branch = 1, Tstar = Tpar;
		else e = -e, Tpar = -Tpar, ds = -ds;
	} else if (branch == 1 && ds > 0) branch = 2, Tss = Tpar;
	else if (branch == 2 && ds < 0) branch = 1, Tstar = Tpar;
	S3   T;
	Real kt = k0;
	if (mu * N > 0) {
		Real theta3;
		if (branch == 0) theta3 = 1 - (Tpar + mu * dN) / (mu * N);
		else if (branch == 1) theta3 = 1 - (Tstar - Tpar + 2 * mu * dN) / (2 * mu * N);
		else theta3 = 1 - (Tpar - Tss + 2 * mu * dN) / (2 * mu * N);
		const Real theta = theta3 > 0 ? std::min(math::cbrt(theta3), Real(1)) : Real(0);
		kt               = k0 * theta;
		Tpar += kt * ds + (branch == 1 ? -1 : 1) * mu * (1 - theta) * dN;
		// back on the virgin curve: reloading past T*, or unloading down to -T* (loading the other way from there)
		if (branch == 2 && Tpar >= Tstar) branch = 0;
		else if (branch == 1 && Tpar <= -Tstar) branch = 0, e = -e, Tpar = -Tpar;
		T = Tpar * e + (Tperp - kt * duPerp);
	} else T = S3::zero();
	const hm::Shear<Real, bool> cut = hm::coulombCut(T, mu, N);
	if (cut.slide) branch = 0;  // full slip: the history is wiped, the contact loads again from the limit
	// the turning points follow the normal force (T* + μ dN, T** - μ dN)
	Tstar += mu * dN, Tss -= mu * dN;

	p.kn = nrm.kn, p.ks = kt;
	(nrm.fnHertz * n).put(p.normalForce);
	cut.elastic.put(p.shearForce), cut.elastic.put(p.shearElastic), e.put(p.mdAxis);
	p.mdTurn   = Vector2r(Tstar, Tss);
	p.mdBranch = branch;
	p.isSliding = cut.slide;
	applyForces(buffers(sc, I), I.id1, I.id2, g, s1, s2, hm::forceOn1(nrm.fnHertz * n, cut.elastic));
	if (sc.trackEnergy) {
		// stored: the Hertz potential and the shear force's in the no-slip spring k0; dissipated: the work of the
		// shear force (trapezoidal) less the change of that store
		const Real eNew = hm::springEnergy(k0, dot(cut.elastic, cut.elastic)), eOld = hm::springEnergy(k0, dot(T0, T0));
		addElastic(sc, hm::normalElasticEnergy(p.kno, un, nrm.sqrtUn, Real(0)) + eNew);
		addPlastic(sc, -dot(Real(0.5) * (T0 + cut.elastic), du) - (eNew - eOld));
	}
	return true;
}

}  // namespace yade
