#include "pkg/dem/ViscEl.hpp"
#include "core/Scene.hpp"
#include "pkg/dem/FusedContact.hpp"

#include <omp.h>

namespace yade {

YADE_PLUGIN(ViscElMat)
YADE_PLUGIN(ViscElPhys)
YADE_PLUGIN(Ip2_ViscElMat_ViscElMat_ViscElPhys)
YADE_PLUGIN(Law2_ScGeom_ViscElPhys_Basic)

namespace {
	bool given(Real x) { return !math::isnan(x); }
	std::string num(Real x) { return realToString(x); }
	std::string matName(const ViscElMat& m) {
		return "ViscElMat" + (m.label.empty() ? std::string() : " '" + m.label + "'") + (m.id >= 0 ? " (id " + std::to_string(m.id) + ")" : std::string());
	}
	const char* const ip2 = "Ip2_ViscElMat_ViscElMat_ViscElPhys";

	// a value of the pair: the Ip2's MatchMaker if it has one, else the mean of the two materials' values (a value
	// only one of them gives is taken as it is; NaN when neither does)
	Real pairValue(const std::shared_ptr<MatchMaker>& mm, const Material& m1, const Material& m2, Real v1, Real v2) {
		if (mm) return (*mm)(m1.id, m2.id, v1, v2);
		if (!given(v1)) return v2;
		if (!given(v2)) return v1;
		return (v1 + v2) / 2;
	}
	void checkRestitution(const char* what, Real e) {
		if (!(e > 0 && e <= 1))
			throw ValueError(std::string(ip2) + ": the restitution coefficient " + what + " must be in (0, 1], not " + num(e) + " (ViscElMat." + what +
			                 " or " + ip2 + "." + what + ").");
	}
	// the effective mass of the contact: m1 m2/(m1 + m2) for two bodies that move, the mass of the body that moves
	// against a fixed one (wall, facet, box, fixed sphere: its mass is infinite), and for two fixed bodies as if both moved
	Real effectiveMass(const Body& b1, const Body& b2) {
		const bool d1 = b1.isDynamic(), d2 = b2.isDynamic();
		const Real m1 = b1.state->mass, m2 = b2.state->mass;
		Real       m;
		if (d1 != d2) m = d1 ? m1 : m2;
		else m = m1 + m2 > 0 ? m1 * m2 / (m1 + m2) : Real(0);
		if (!d1 && !d2 && !(m > 0)) m = std::max(m1, m2);
		if (!(m > 0) || !math::isfinite(m))
			throw ValueError(std::string(ip2) + ": the effective mass of bodies #" + std::to_string(b1.id) + " and #" + std::to_string(b2.id) + " is " + num(m) +
			                 " (masses " + num(m1) + ", " + num(m2) + "); the tc/en/et and young/poisson/en parameterisations need positive masses.");
		return m;
	}
}

void Ip2_ViscElMat_ViscElMat_ViscElPhys::fill(ViscElPhys& p, const ViscElMat& m1, const ViscElMat& m2, const Interaction& I) const {
	for (const ViscElMat* m : { &m1, &m2 }) {
		if (m->lubrication)
			throw std::runtime_error(matName(*m) + ": lubrication=True is not available in this version (the documentation gives no formula for the effective restitution coefficient as a function of the Stokes number; see doc/laws-viscel.md).");
		if (!(m->mR >= 0)) throw ValueError(matName(*m) + ": the rolling resistance mR must be >= 0, not " + num(m->mR) + ".");
		if (m->mR > 0 && m->mRtype != 1 && m->mRtype != 2) throw ValueError(matName(*m) + ": mRtype must be 1 or 2, not " + std::to_string(m->mRtype) + ".");
	}
	const Body& b1 = *(*scene->bodies)[I.id1];
	const Body& b2 = *(*scene->bodies)[I.id2];
	auto*       geom = dynamic_cast<const GenericSpheresContact*>(I.geom.get());
	if (!geom) throw std::runtime_error(std::string(ip2) + " needs a GenericSpheresContact geometry (ScGeom), not " + (I.geom ? I.geom->getClassName() : std::string("None")) + ".");
	const Real R1 = geom->refR1 > 0 ? geom->refR1 : geom->refR2, R2 = geom->refR2 > 0 ? geom->refR2 : geom->refR1;
	const Real tcv = pairValue(tc, m1, m2, m1.tc, m2.tc), env = pairValue(en, m1, m2, m1.en, m2.en), etv = pairValue(et, m1, m2, m1.et, m2.et);
	const bool direct1 = given(m1.kn) || given(m1.ks) || given(m1.cn) || given(m1.cs);
	const bool direct2 = given(m2.kn) || given(m2.ks) || given(m2.cn) || given(m2.cs);
	viscel::Params k;
	if (given(tcv)) {
		// contact time and restitution coefficients [Pournin2001]
		for (const ViscElMat* m : { &m1, &m2 })
			if (given(m->kn) || given(m->ks) || given(m->cn) || given(m->cs))
				throw ValueError(matName(*m) + ": kn, ks, cn and cs cannot be set if tc, en or et is defined (the contact time tc=" + num(tcv) +
				                 " is given; " + ip2 + ").");
		if (!(tcv > 0)) throw ValueError(std::string(ip2) + ": the contact time tc must be > 0, not " + num(tcv) + " (ViscElMat.tc or " + ip2 + ".tc).");
		if (!given(env) || !given(etv))
			throw ValueError(std::string(ip2) + ": the contact time tc is given, but not the restitution coefficient" + (!given(env) ? " en" : "") +
			                 (!given(env) && !given(etv) ? " and" : "") + (!given(etv) ? " et" : "") + " (ViscElMat.en, ViscElMat.et or " + ip2 + ".en, .et).");
		checkRestitution("en", env), checkRestitution("et", etv);
		k = viscel::fromContactTime(effectiveMass(b1, b2), tcv, env, etv);
	} else if (direct1 || direct2) {
		// stiffnesses and viscosities of each particle, or Young's modulus and Poisson's ratio instead of kn, ks
		for (const ViscElMat* m : { &m1, &m2 })
			if (given(m->en) || given(m->et))
				throw ValueError(matName(*m) + ": kn, ks, cn and cs cannot be set if tc, en or et is defined (en or et is given together with kn/ks/cn/cs in the contact of materials " +
				                 std::to_string(m1.id) + " and " + std::to_string(m2.id) + "; " + ip2 + ").");
		if (en || et) throw ValueError(std::string(ip2) + ": en/et MatchMakers are given, but the materials define kn/ks/cn/cs (conflicting parameterisations).");
		Real kn_[2], ks_[2], cn_[2], cs_[2];
		const ViscElMat* ms[2] = { &m1, &m2 };
		const Real       d[2]  = { 2 * R1, 2 * R2 };
		for (int i = 0; i < 2; i++) {
			const ViscElMat& m = *ms[i];
			if (!given(m.kn) && !(m.young > 0)) throw ValueError(matName(m) + ": young must be > 0 when kn is not given (kn = young*diameter), not " + num(m.young) + ".");
			if (!given(m.ks) && !(m.poisson >= 0)) throw ValueError(matName(m) + ": poisson must be >= 0 when ks is not given (ks = poisson*kn), not " + num(m.poisson) + ".");
			kn_[i] = given(m.kn) ? m.kn : m.young * d[i];
			ks_[i] = given(m.ks) ? m.ks : m.poisson * kn_[i];
			cn_[i] = m.cn, cs_[i] = m.cs;
			if (!given(m.cn) || !given(m.cs))
				throw ValueError(matName(m) + ": the damping constants cn and cs must both be given with kn/ks (or young/poisson) (cn=" + num(m.cn) + ", cs=" + num(m.cs) +
				                 "; set 0 for no damping).");
			if (!(kn_[i] > 0)) throw ValueError(matName(m) + ": the normal stiffness kn must be > 0, not " + num(kn_[i]) + ".");
			if (!(ks_[i] >= 0)) throw ValueError(matName(m) + ": the shear stiffness ks must be >= 0, not " + num(ks_[i]) + ".");
			if (!(cn_[i] >= 0)) throw ValueError(matName(m) + ": the normal viscous constant cn must be >= 0, not " + num(cn_[i]) + ".");
			if (!(cs_[i] >= 0)) throw ValueError(matName(m) + ": the shear viscous constant cs must be >= 0, not " + num(cs_[i]) + ".");
		}
		k = { viscel::combine(kn_[0], kn_[1]), viscel::combine(cn_[0], cn_[1]), viscel::combine(ks_[0], ks_[1]), viscel::combine(cs_[0], cs_[1]) };
	} else if (given(env)) {
		// Young's modulus, Poisson's ratio and the normal restitution [Schwager2007]; no tangential damping
		checkRestitution("en", env);
		if (given(etv)) checkRestitution("et", etv);
		const ViscElMat* ms[2] = { &m1, &m2 };
		const Real       d[2]  = { 2 * R1, 2 * R2 };
		Real             kn_[2], ks_[2];
		for (int i = 0; i < 2; i++) {
			if (!(ms[i]->young > 0)) throw ValueError(matName(*ms[i]) + ": young must be > 0, not " + num(ms[i]->young) + ".");
			if (!(ms[i]->poisson >= 0)) throw ValueError(matName(*ms[i]) + ": poisson must be >= 0, not " + num(ms[i]->poisson) + ".");
			kn_[i] = ms[i]->young * d[i], ks_[i] = ms[i]->poisson * kn_[i];
		}
		k.kn = viscel::combine(kn_[0], kn_[1]), k.ks = viscel::combine(ks_[0], ks_[1]);
		k.cn = 2 * viscel::noPullDampingRatio(env) * math::sqrt(k.kn * effectiveMass(b1, b2));
		k.cs = 0;
	} else {
		throw ValueError(std::string(ip2) + ": the contact of " + matName(m1) + " and " + matName(m2) +
		                 " is not parameterised: give tc, en and et; or kn, ks, cn and cs; or young, poisson, cn and cs; or young, poisson and en.");
	}
	p.kn = k.kn, p.cn = k.cn, p.ks = k.ks, p.cs = k.cs;
	const Real phi = frictAngle ? (*frictAngle)(m1.id, m2.id, m1.frictionAngle, m2.frictionAngle) : std::min(m1.frictionAngle, m2.frictionAngle);
	p.tangensOfFrictionAngle = math::tan(phi);
	p.mR                     = viscel::combine(m1.mR, m2.mR);
	if (p.mR > 0 && m1.mRtype != m2.mRtype)
		throw ValueError(std::string(ip2) + ": the materials' rolling resistance types differ (mRtype " + std::to_string(m1.mRtype) + " and " + std::to_string(m2.mRtype) + ").");
	p.mRtype = m1.mRtype;
}

void Ip2_ViscElMat_ViscElMat_ViscElPhys::go(const std::shared_ptr<Material>& b1, const std::shared_ptr<Material>& b2, Interaction& I) {
	if (I.phys) return;
	auto p = std::make_shared<ViscElPhys>();
	fill(*p, static_cast<const ViscElMat&>(*b1), static_cast<const ViscElMat&>(*b2), I);
	I.phys = p;
}

// The law's kernel description (pkg/dem/FusedContact.hpp): the formulas of namespace viscel composed for one contact
// (go(), the capillary law's contacts) or four, with the fused kernels' rows below
struct ViscElKernel {
	using Law  = Law2_ScGeom_ViscElPhys_Basic;
	using Phys = ViscElPhys;
	static bool fusable(const Law&) { return true; }
	// the rows: kn, normalForce, ks, shearForce, tangensOfFrictionAngle, cn, cs, Fn, Fv, mR, then the int mRtype
	static Real*         base(ViscElPhys& p) { return &p.kn; }
	static constexpr int KN = 0, NF = YADE_ROW_OFFSET(ViscElPhys, kn, normalForce), KS = YADE_ROW_OFFSET(ViscElPhys, kn, ks),
	                     SF = YADE_ROW_OFFSET(ViscElPhys, kn, shearForce), TAN = YADE_ROW_OFFSET(ViscElPhys, kn, tangensOfFrictionAngle),
	                     CN = YADE_ROW_OFFSET(ViscElPhys, kn, cn), CS = YADE_ROW_OFFSET(ViscElPhys, kn, cs), FN = YADE_ROW_OFFSET(ViscElPhys, kn, Fn),
	                     FV = YADE_ROW_OFFSET(ViscElPhys, kn, Fv), MR = YADE_ROW_OFFSET(ViscElPhys, kn, mR);
	static constexpr int MRTYPE = YADE_BYTE_OFFSET(ViscElPhys, kn, mRtype);
	static_assert(NF == KN + 1 && KS == NF + 3 && SF == KS + 1 && TAN == SF + 3 && CN == TAN + 1 && CS == CN + 1 && FV == FN + 1,
	              "ViscElPhys's rows: kn, normalForce, ks, shearForce, tangensOfFrictionAngle, cn, cs, ..., Fn, Fv");
	template <class T> struct In {
		T     kn, ks, tanPhi, cn, cs, mR, mRtype;
		V3<T> fs0;
	};
	template <class T> static YADE_ALWAYS_INLINE In<T> load(const Rows<T>& p) {
		In<T> in;
		p.get4(KS, in.ks, in.fs0.x, in.fs0.y, in.fs0.z);
		in.kn = p.get(KN), in.tanPhi = p.get(TAN), in.cn = p.get(CN), in.cs = p.get(CS), in.mR = p.get(MR), in.mRtype = p.getInt(MRTYPE);
		return in;
	}
	template <class T, class M> struct Out {
		viscel::Forces<T, M> F;
		V3<T>                c1x, c2x, fsRot, shearInc, wRel, m1, nf, f, t1, t2;
		T                    vn, dt, invDt;
		M                    gone, rolling, rolling1;  // (rolling resistance: of type 1)
	};
	// fAttract: an attraction along the normal added to the force on #1 (the capillary law's; 0 here)
	template <class T, class M> static YADE_ALWAYS_INLINE Out<T, M> computeWith(const In<T>& in, const ContactGeom<T>& g, T fAttract) {
		using namespace viscel;
		Out<T, M> o;
		o.gone  = g.un < splat<T>(0);
		o.dt    = g.dt;
		o.invDt = laneSelect(o.dt > splat<T>(0), splat<T>(1) / o.dt, splat<T>(0));
		o.c1x = g.contactPoint - g.x1, o.c2x = g.contactPoint - g.x2;
		o.vn       = approachSpeed(g.n, g.v1, g.w1, o.c1x, g.v2, g.w2, o.c2x);
		o.shearInc = g.shearInc;
		o.fsRot    = rotateToPlane(in.fs0, g.orth, g.twist);
		o.F        = forces<T, M>(in.kn, in.cn, in.ks, in.cs, in.tanPhi, g.un, o.vn, g.n, o.fsRot, o.shearInc, o.invDt);
		o.rolling  = in.mR > splat<T>(0);
		o.rolling1 = in.mRtype == splat<T>(1);
		if constexpr (std::is_same_v<T, Real>) {
			o.wRel = o.m1 = S3::zero();
			if (o.rolling) {
				o.wRel = g.w1 - g.w2;
				o.m1   = o.rolling1 ? rollingMoment1(in.mR, o.F.fn, o.wRel) : rollingMoment2(in.mR, o.F.fn, o.wRel, cross(g.w1, o.c1x) - cross(g.w2, o.c2x));
			}
			o.f = fAttract != 0 ? o.F.f + fAttract * g.n : o.F.f;
		} else {
			const V3<T> wRel = g.w1 - g.w2;
			const V3<T> m    = laneSelect(o.rolling1, rollingMoment1(in.mR, o.F.fn, wRel), rollingMoment2(in.mR, o.F.fn, wRel, cross(g.w1, o.c1x) - cross(g.w2, o.c2x)));
			o.wRel = laneSelect(o.rolling, wRel, V3<T>::zero()), o.m1 = laneSelect(o.rolling, m, V3<T>::zero());
			o.f    = laneSelect(fAttract != splat<T>(0), o.F.f + fAttract * g.n, o.F.f);
		}
		const Torques<T> t = torques(o.f, o.c1x, o.c2x, o.m1);
		o.t1 = t.t1, o.t2 = t.t2;
		o.nf = (o.F.fn - fAttract) * g.n;
		return o;
	}
	template <class T, class M> static YADE_ALWAYS_INLINE Out<T, M> compute(const Law&, const In<T>& in, const ContactGeom<T>& g) {
		return computeWith<T, M>(in, g, splat<T>(0));
	}
	template <class T, class M> static YADE_ALWAYS_INLINE void store(const Rows<T>& p, const In<T>& in, const Out<T, M>& o) {
		p.put4(NF, o.nf.x, o.nf.y, o.nf.z, in.ks);  // (ks and tangensOfFrictionAngle written again: rows of four)
		p.put4(SF, o.F.fsEl.x, o.F.fsEl.y, o.F.fsEl.z, in.tanPhi);
		p.put2(FN, o.F.fnEl, o.F.fv);
	}
	// the springs' energy; the dashpots' dissipation (the shear dashpot's where the contact sticks); the slip; the
	// rolling resistance's work (plastic for type 1, viscous for type 2)
	static constexpr EnergyTerm energyTerms[] = { { "elastPotential", true }, { "viscDissip", false }, { "plastDissip", false }, { "plastDissip", false },
		                                          { "viscDissip", false } };
	template <class T, class M> static YADE_ALWAYS_INLINE void energies(const In<T>& in, const Out<T, M>& o, T* v, M* has) {
		using namespace viscel;
		v[0] = elasticEnergy(in.kn, in.ks, o.F.fnEl, o.F.fsEl), has[0] = allLanes<M>();
		v[1] = normalDissipation(o.F.fn, o.F.fnEl, o.vn, o.dt) + laneSelect(o.F.slide, splat<T>(0), shearViscousDissipation(in.cs, o.shearInc, o.invDt));
		has[1] = allLanes<M>();
		v[2] = slipDissipation(in.ks, o.F.fs, o.shearInc, o.F.fsEl, o.fsRot), has[2] = o.F.slide;
		v[3] = v[4] = rollingDissipation(o.m1, o.wRel, o.dt);
		has[3] = o.rolling & o.rolling1, has[4] = o.rolling & !o.rolling1;
	}
};
YADE_FUSED_KERNEL(fused::SphereSphere, ViscElKernel)
YADE_FUSED_KERNEL(fused::WallSphere, ViscElKernel)

namespace viscel {
	namespace {
		// (slots per thread, as in FrictPhys.cpp)
		__attribute__((tls_model("initial-exec"))) thread_local EnergyTracker::Slot viscSlot;
	}
	void addViscous(Scene& sc, Real e) { sc.energy->addDeferrable("viscDissip", e, false, viscSlot); }

	Contact contactOf(Scene& sc, const Interaction& I, const ScGeom& g) {
		const State&     s1 = *(*sc.bodies)[I.id1]->state;
		const ImageState image2(sc, I, *(*sc.bodies)[I.id2]->state);  // (#2's image in a periodic cell)
		const State&     s2 = image2.get();
		Contact      c;
		c.n   = S3(g.normal);
		c.c1x = S3(g.contactPoint) - S3(s1.pos);
		c.c2x = S3(g.contactPoint) - S3(s2.pos);
		c.w1 = S3(s1.angVel), c.w2 = S3(s2.angVel);
		c.vn = approachSpeed(c.n, S3(s1.vel), c.w1, c.c1x, S3(s2.vel), c.w2, c.c2x);
		return c;
	}

	void addForces(Scene& sc, const Interaction& I, const S3& f, const Torques<Real>& t) {
		auto& F = sc.forces;
		F.grow(I.id1), F.grow(I.id2);
		const int th = omp_get_thread_num();
		if (th) F.markUnsynced();
		Vector3r *force = F.forceData(th), *torque = F.torqueData(th);
		addTo(force[I.id1], f);
		subFrom(force[I.id2], f);
		addTo(torque[I.id1], t.t1);
		addTo(torque[I.id2], t.t2);
	}

	void contactLaw(Scene& sc, ScGeom& g, ViscElPhys& p, const Interaction& I, Real fAttract) {
		using K                   = ViscElKernel;
		const ImageState        image2(sc, I, *(*sc.bodies)[I.id2]->state);  // (#2's image in a periodic cell)
		const ContactGeom<Real> c = contactGeomOf(g, KinRef(*(*sc.bodies)[I.id1]->state), KinRef(image2.get()), Vector3r::Zero(), sc.dt);
		const Rows<Real>        rows { K::base(p) };
		const auto              in = K::load(rows);
		const auto              o  = K::computeWith<Real, bool>(in, c, fAttract);
		addForces(sc, I, o.f, { o.t1, o.t2 });
		K::store(rows, in, o);
		if (sc.trackEnergy) EnergySlots<K>::add(sc, in, o);
	}
}  // namespace viscel

bool Law2_ScGeom_ViscElPhys_Basic::go(IGeom& ig, IPhys& ip, Interaction& I) {
	ScGeom& g = static_cast<ScGeom&>(ig);
	if (g.penetrationDepth < 0) return false;
	viscel::contactLaw(*scene, g, static_cast<ViscElPhys&>(ip), I, 0);
	return true;
}

}  // namespace yade
