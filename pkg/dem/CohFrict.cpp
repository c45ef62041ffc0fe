#include "pkg/dem/CohFrict.hpp"
#include "pkg/dem/FusedContact.hpp"
#include "core/Scene.hpp"
#include "pkg/common/Engines.hpp"

#include <mutex>
#include <omp.h>

namespace yade {

YADE_PLUGIN(CohFrictMat)
YADE_PLUGIN(CohFrictPhys)
YADE_PLUGIN(Ip2_CohFrictMat_CohFrictMat_CohFrictPhys)
YADE_PLUGIN(Law2_ScGeom6D_CohFrictPhys_CohesionMoment)

namespace {
	std::string matName(const Material& m) {
		std::string s = m.getClassName();
		if (!m.label.empty()) s += " '" + m.label + "'";
		if (m.id >= 0) s += " (O.materials[" + std::to_string(m.id) + "])";
		return s;
	}
	void require(bool ok, const Material& m, const char* attr, Real v, const char* range) {
		if (ok) return;
		throw ValueError(matName(m) + ": " + attr + " must be " + range + " (not " + realToString(v) + ").");
	}
	// the weaker of two strengths or plastic coefficients, a negative one meaning no limit (the other then rules)
	Real weakest(Real a, Real b) {
		if (a < 0) return b;
		if (b < 0) return a;
		return std::min(a, b);
	}
	// harmonic average of two non-negative factors (0 when both are)
	Real harmonic(Real a, Real b) { return a + b > 0 ? 2 * a * b / (a + b) : Real(0); }
	// the energies' slots per thread (see FrictPhys.cpp)
	__attribute__((tls_model("initial-exec"))) thread_local EnergyTracker::Slot plastSlot, elastSlot;
}

// ---------- CohFrictMat ----------
void CohFrictMat::postLoad(const std::string& a) { checkOwn(a); }
void CohFrictMat::checkOwn(const std::string& a) const {
	const bool all = a.empty();
	if (all || a == "alphaKr") require(math::isfinite(double(alphaKr)) && alphaKr >= 0, *this, "alphaKr", alphaKr, "finite and >= 0");
	if (all || a == "alphaKtw") require(math::isfinite(double(alphaKtw)) && alphaKtw >= 0, *this, "alphaKtw", alphaKtw, "finite and >= 0");
	// (negative strengths and plastic coefficients are documented: elastic, no limit)
	if (all || a == "etaRoll") require(math::isfinite(double(etaRoll)), *this, "etaRoll", etaRoll, "finite (negative: elastic)");
	if (all || a == "etaTwist") require(math::isfinite(double(etaTwist)), *this, "etaTwist", etaTwist, "finite (negative: elastic)");
	if (all || a == "normalCohesion") require(math::isfinite(double(normalCohesion)), *this, "normalCohesion", normalCohesion, "finite (negative: elastic)");
	if (all || a == "shearCohesion") require(math::isfinite(double(shearCohesion)), *this, "shearCohesion", shearCohesion, "finite (negative: elastic)");
}
void CohFrictMat::check() const {
	require(math::isfinite(double(young)) && young > 0, *this, "young", young, "finite and > 0");
	require(math::isfinite(double(poisson)) && poisson >= 0, *this, "poisson", poisson, "finite and >= 0");
	require(math::isfinite(double(frictionAngle)) && frictionAngle >= 0 && frictionAngle < math::pi / 2, *this, "frictionAngle", frictionAngle,
	        "in [0, pi/2)");
	checkOwn("");
}

// ---------- Ip2 ----------
void Ip2_CohFrictMat_CohFrictMat_CohFrictPhys::bond(CohFrictPhys& p, IGeom* ig, const CohFrictMat& m1, const CohFrictMat& m2,
                                                    const Ip2_CohFrictMat_CohFrictMat_CohFrictPhys* ip2, const State* st1, const State* st2) {
	auto* gs = dynamic_cast<GenericSpheresContact*>(ig);
	if (!gs) return;
	const Real r  = std::min(gs->refR1 > 0 ? gs->refR1 : gs->refR2, gs->refR2 > 0 ? gs->refR2 : gs->refR1);
	const Real cn = ip2 && ip2->normalCohesion ? (*ip2->normalCohesion)(m1.id, m2.id, m1.normalCohesion, m2.normalCohesion)
	                                           : weakest(m1.normalCohesion, m2.normalCohesion);
	const Real cs = ip2 && ip2->shearCohesion ? (*ip2->shearCohesion)(m1.id, m2.id, m1.shearCohesion, m2.shearCohesion)
	                                          : weakest(m1.shearCohesion, m2.shearCohesion);
	if (math::isnan(double(cn)) || math::isnan(double(cs)))
		throw ValueError("Ip2_CohFrictMat_CohFrictMat_CohFrictPhys: the normalCohesion or shearCohesion MatchMaker gave NaN for materials " + matName(m1) + " and " +
		                 matName(m2) + ".");
	// a_i = C_i min(R1, R2)² (a negative strength: no limit, kept negative)
	p.normalAdhesion = cn >= 0 ? cn * r * r : Real(-1);
	p.shearAdhesion  = cs >= 0 ? cs * r * r : Real(-1);
	p.cohesionBroken = false;
	p.initCohesion   = false;
	p.moment_bending = p.moment_twist = Vector3r::Zero();
	if (auto* g6 = dynamic_cast<ScGeom6D*>(ig))
		if (st1 && st2) g6->initRotations(*st1, *st2);
}

void Ip2_CohFrictMat_CohFrictMat_CohFrictPhys::go(const std::shared_ptr<Material>& b1, const std::shared_ptr<Material>& b2, Interaction& I) {
	if (I.phys) return;
	const CohFrictMat& m1 = static_cast<const CohFrictMat&>(*b1);
	const CohFrictMat& m2 = static_cast<const CohFrictMat&>(*b2);
	auto*              geom = dynamic_cast<GenericSpheresContact*>(I.geom.get());
	if (!geom)
		throw std::runtime_error("Ip2_CohFrictMat_CohFrictMat_CohFrictPhys needs a GenericSpheresContact geometry (ScGeom6D), not " +
		                         (I.geom ? I.geom->getClassName() : std::string("None")) + ".");
	m1.check(), m2.check();
	auto p  = std::make_shared<CohFrictPhys>();
	Real Ra = geom->refR1 > 0 ? geom->refR1 : geom->refR2;
	Real Rb = geom->refR2 > 0 ? geom->refR2 : geom->refR1;
	// kn, ks and the friction angle as Ip2_FrictMat_FrictMat_FrictPhys: harmonic averages of k_i = E_i D_i and of
	// poisson_i k_i
	Real Ea = m1.young, Eb = m2.young, Va = m1.poisson, Vb = m2.poisson;
	Real Kn = 2 * Ea * Ra * Eb * Rb / (Ea * Ra + Eb * Rb);
	Real Ks = (Ea * Ra * Va + Eb * Rb * Vb > 0) ? 2 * Ea * Ra * Va * Eb * Rb * Vb / (Ea * Ra * Va + Eb * Rb * Vb) : Real(0);
	Real phi = frictAngle ? (*frictAngle)(m1.id, m2.id, m1.frictionAngle, m2.frictionAngle) : std::min(m1.frictionAngle, m2.frictionAngle);
	if (!(phi >= 0 && phi < math::pi / 2))
		throw ValueError("Ip2_CohFrictMat_CohFrictMat_CohFrictPhys: the friction angle of materials " + matName(m1) + " and " + matName(m2) +
		                 " must be in [0, pi/2) (not " + realToString(phi) + ").");
	p->kn                     = Kn;
	p->ks                     = Ks;
	p->tangensOfFrictionAngle = math::tan(phi);
	// kr = ks alphaKr R1 R2, ktw = ks alphaKtw R1 R2 (the materials' factors: harmonic average, equal for one material)
	p->kr  = Ks * harmonic(m1.alphaKr, m2.alphaKr) * Ra * Rb;
	p->ktw = Ks * harmonic(m1.alphaKtw, m2.alphaKtw) * Ra * Rb;
	// rolling and twisting strengths (dimensionless: the law multiplies by the smaller radius and |Fn|); the weaker
	p->maxRollPl         = weakest(m1.etaRoll, m2.etaRoll);
	p->maxTwistPl        = weakest(m1.etaTwist, m2.etaTwist);
	p->momentRotationLaw = m1.momentRotationLaw && m2.momentRotationLaw;
	p->fragile           = m1.fragile || m2.fragile;
	if ((setCohesionNow || setCohesionOnNewContacts) && m1.isCohesive && m2.isCohesive) {
		const State *s1 = nullptr, *s2 = nullptr;
		if (scene && size_t(I.id1) < scene->bodies->size() && size_t(I.id2) < scene->bodies->size() && (*scene->bodies)[I.id1] && (*scene->bodies)[I.id2])
			s1 = (*scene->bodies)[I.id1]->state.get(), s2 = (*scene->bodies)[I.id2]->state.get();
		bond(*p, I.geom.get(), m1, m2, this, s1, s2);
	}
	I.phys = p;
}

// ---------- Law2 ----------
void Law2_ScGeom6D_CohFrictPhys_CohesionMoment::postLoad(const std::string& a) {
	if ((a.empty() || a == "creep_viscosity") && !(creep_viscosity > 0))
		throw ValueError("Law2_ScGeom6D_CohFrictPhys_CohesionMoment.creep_viscosity must be > 0 (not " + realToString(creep_viscosity) + ").");
}

Real Law2_ScGeom6D_CohFrictPhys_CohesionMoment::creepViscosity(const CohFrictPhys& p) const {
	// (the interaction's own viscosity when set, else the law's)
	return p.creep_viscosity > 0 ? p.creep_viscosity : creep_viscosity;
}

void Law2_ScGeom6D_CohFrictPhys_CohesionMoment::beginStepSlow() const {
	const long it = scene->iter;
	static std::mutex           m;
	std::lock_guard<std::mutex> lock(m);
	if (stepSeen.load(std::memory_order_relaxed) == it) return;
	stepIp2         = nullptr;
	stepCohesionNow = false;
	for (const auto& e : scene->engines) {
		auto* il = dynamic_cast<InteractionLoop*>(e.get());
		if (!il) continue;
		bool mine = false;
		for (const auto& f : il->lawDispatcher->functors)
			if (f.get() == this) mine = true;
		if (!mine) continue;
		for (const auto& f : il->physDispatcher->functors)
			if (auto* ip2 = dynamic_cast<Ip2_CohFrictMat_CohFrictMat_CohFrictPhys*>(f.get())) {
				if (!stepIp2) stepIp2 = ip2;
				if (ip2->setCohesionNow) {
					stepCohesionNow    = true;
					stepIp2            = ip2;
					ip2->setCohesionNow = false;  // (bonds in this step only)
				}
			}
		break;
	}
	stepSeen.store(it, std::memory_order_release);
}

bool Law2_ScGeom6D_CohFrictPhys_CohesionMoment::lost(CohFrictPhys& p) const {
	if (!neverErase) return false;
	p.normalForce = p.shearForce = p.moment_bending = p.moment_twist = Vector3r::Zero();
	return true;
}

namespace {
	void breakBond(CohFrictPhys& p) {
		p.cohesionBroken = true;
		p.normalAdhesion = p.shearAdhesion = 0;
	}
}

bool Law2_ScGeom6D_CohFrictPhys_CohesionMoment::go(IGeom& ig, IPhys& ip, Interaction& I) {
	Scene& sc = *scene;
	auto&  F  = sc.forces;
	F.grow(I.id1), F.grow(I.id2);
	const int t = omp_get_thread_num();
	if (t) F.markUnsynced();
	const ImageState image2(sc, I, *(*sc.bodies)[I.id2]->state);  // (#2's image in a periodic cell)
	return apply(static_cast<ScGeom6D&>(ig), static_cast<CohFrictPhys&>(ip), I.id1, I.id2, *(*sc.bodies)[I.id1]->state, image2.get(), F.forceData(t),
	             F.torqueData(t));
}

// The law's kernel description (pkg/dem/FusedContact.hpp): the formulas of namespace cohfrict composed for the common
// contact (no bond made or breaking, no tension beyond the strength: compute's `rare` gives the others to
// applyGeneral), for one contact (apply(), the fused kernel one at a time) or four. The total form's plastic rotation
// turns the geometry's initialOrientation2 (storeGeom).
struct CohFrictKernel {
	using Law  = Law2_ScGeom6D_CohFrictPhys_CohesionMoment;
	using Phys = CohFrictPhys;
	template <class T> using Rot = fused::Rotations6D<T>;
	// (twist creep turns twistCreep by the sine and cosine of an angle in every contact, traceEnergy sums across the
	// threads: applyGeneral's, on the generic path)
	static bool           fusable(const Law& L) { return !L.twist_creep && !L.traceEnergy; }
	static constexpr bool rareLanes = true, storesGeom = true;
	// the rows: kn, normalForce, ks, shearForce, tangensOfFrictionAngle, kr, ktw, (cohesionDisablesFriction,
	// cohesionBroken, fragile), normalAdhesion, shearAdhesion, unp, unpMax, (momentRotationLaw, initCohesion),
	// creep_viscosity, maxRollPl, maxTwistPl, moment_twist, moment_bending; the flags are bytes of the words between
	static Real*         base(CohFrictPhys& p) { return &p.kn; }
	static constexpr int KN = 0, NF = YADE_ROW_OFFSET(CohFrictPhys, kn, normalForce), KS = YADE_ROW_OFFSET(CohFrictPhys, kn, ks),
	                     SF = YADE_ROW_OFFSET(CohFrictPhys, kn, shearForce), TAN = YADE_ROW_OFFSET(CohFrictPhys, kn, tangensOfFrictionAngle),
	                     KR = YADE_ROW_OFFSET(CohFrictPhys, kn, kr), KTW = YADE_ROW_OFFSET(CohFrictPhys, kn, ktw),
	                     NA = YADE_ROW_OFFSET(CohFrictPhys, kn, normalAdhesion), SA = YADE_ROW_OFFSET(CohFrictPhys, kn, shearAdhesion),
	                     UNP = YADE_ROW_OFFSET(CohFrictPhys, kn, unp), UNPMAX = YADE_ROW_OFFSET(CohFrictPhys, kn, unpMax),
	                     CV = YADE_ROW_OFFSET(CohFrictPhys, kn, creep_viscosity), MRP = YADE_ROW_OFFSET(CohFrictPhys, kn, maxRollPl),
	                     MTP = YADE_ROW_OFFSET(CohFrictPhys, kn, maxTwistPl), MT = YADE_ROW_OFFSET(CohFrictPhys, kn, moment_twist),
	                     MB = YADE_ROW_OFFSET(CohFrictPhys, kn, moment_bending), span = MB + 3, geomSpan = fused::ScGeom6DRows::span;
	static constexpr int B_NOFRICT = YADE_BYTE_OFFSET(CohFrictPhys, kn, cohesionDisablesFriction), B_BROKEN = YADE_BYTE_OFFSET(CohFrictPhys, kn, cohesionBroken),
	                     B_FRAGILE = YADE_BYTE_OFFSET(CohFrictPhys, kn, fragile), B_MOMENTS = YADE_BYTE_OFFSET(CohFrictPhys, kn, momentRotationLaw),
	                     B_INIT = YADE_BYTE_OFFSET(CohFrictPhys, kn, initCohesion);
	static constexpr int W1 = TAN + 3, W2 = UNPMAX + 1;  // the words of the flags
	static_assert(NF == KN + 1 && KS == NF + 3 && SF == KS + 1 && TAN == SF + 3 && KR == TAN + 1 && KTW == KR + 1 && NA == W1 + 1 && SA == NA + 1 &&
	                      UNP == SA + 1 && UNPMAX == UNP + 1 && CV == W2 + 1 && MRP == CV + 1 && MTP == MRP + 1 && MT == MTP + 1 && MB == MT + 3,
	              "CohFrictPhys's rows: kn, normalForce, ks, shearForce, tangensOfFrictionAngle, kr, ktw, a word of flags, normalAdhesion, shearAdhesion, unp, "
	              "unpMax, a word of flags, creep_viscosity, maxRollPl, maxTwistPl, moment_twist, moment_bending");
	static constexpr int RB = int(sizeof(Real));  // (bytes in a word)
	static_assert(B_NOFRICT / RB == W1 && B_BROKEN / RB == W1 && B_FRAGILE / RB == W1 && B_MOMENTS / RB == W2 && B_INIT / RB == W2 && sizeof(bool) == 1,
	              "CohFrictPhys's flags: cohesionDisablesFriction, cohesionBroken, fragile in one word, momentRotationLaw, initCohesion in the next");
	// whether the bool at byte b of a word read as a Real is set (the other bytes of the word: other flags, padding)
	static YADE_ALWAYS_INLINE bool flag(Real word, int b) {
		uint64_t u;
		std::memcpy(&u, &word, sizeof u);
		return (u & (uint64_t(0xff) << (8 * (b % 8)))) != 0;
	}
#if defined(YADE_AVX2_CLONES)
	static YADE_ALWAYS_INLINE LanesMask flag(Lanes word, int b) {
		LanesMask u;
		std::memcpy(&u, &word, sizeof u);
		return (u & (LanesMask {} + (0xffl << (8 * (b % 8))))) != 0;
	}
#endif
	template <class T> struct In {
		using M = MaskOf<T>;
		T              kn, ks, tanPhi, kr, ktw, an, as, unp, cv, maxRoll, maxTwist;
		V3<T>          fs0;  // the shear force of the previous step
		M              noFriction, broken, fragile, moments, init;
		const Rows<T>* rows;  // (the moments of the previous step are read by the incremental form only: moments0)
	};
	// the moments of the previous step: twist, bending
	template <class T> static YADE_ALWAYS_INLINE void moments0(const In<T>& in, V3<T>& mt0, V3<T>& mb0) {
		in.rows->get4(MT, mt0.x, mt0.y, mt0.z, mb0.x);
		mb0.y = in.rows->get(MB + 1), mb0.z = in.rows->get(MB + 2);
	}
	template <class T> static YADE_ALWAYS_INLINE In<T> load(const Rows<T>& p) {
		In<T> in;
		T     w1, w2, unused;
		p.get4(KS, in.ks, in.fs0.x, in.fs0.y, in.fs0.z);
		p.get4(TAN, in.tanPhi, in.kr, in.ktw, w1);
		p.get4(NA, in.an, in.as, in.unp, unused);
		p.get4(W2, w2, in.cv, in.maxRoll, in.maxTwist);
		in.rows       = &p;
		in.kn         = p.get(KN);
		if constexpr (std::is_same_v<T, Real> && sizeof(Real) != 8) {
			// (a long double's load keeps only ten of its sixteen bytes: the flags read from memory, byte by byte)
			const char* b = reinterpret_cast<const char*>(p.p);
			in.noFriction = b[B_NOFRICT] != 0, in.broken = b[B_BROKEN] != 0, in.fragile = b[B_FRAGILE] != 0;
			in.moments = b[B_MOMENTS] != 0, in.init = b[B_INIT] != 0;
		} else {
			in.noFriction = flag(w1, B_NOFRICT), in.broken = flag(w1, B_BROKEN), in.fragile = flag(w1, B_FRAGILE);
			in.moments = flag(w2, B_MOMENTS), in.init = flag(w2, B_INIT);
		}
		return in;
	}
	template <class T, class M> struct Out {
		T                       fn, mtS;  // normal force (compression positive), twist moment along n
		V3<T>                   nf, fs, mb, mt, f, t1, t2;
		cohfrict::ShearForce<T, M>   sf;
		cohfrict::CappedMoment<T, M> cb;
		cohfrict::CappedScalar<T, M> ct;
		cohfrict::PlasticTurn<T, M>  turn;  // (total form: where a capped moment turned the reference)
		M                       gone, rare, mslide;
	};
	template <class M> static YADE_ALWAYS_INLINE M maskNot(M m) { return M(m == M {}); }
	template <class T, class M> static YADE_ALWAYS_INLINE Out<T, M> compute(const Law& L, const In<T>& in, const ContactGeom<T>& g, const Rot<T>& x) {
		using namespace cohfrict;
		Out<T, M> o;
		L.beginStep();
		o.gone = M {};
		// the normal force; tension beyond the strength (the contact ends, a bond breaks or yields), a bond to be made:
		// rare
		o.fn   = normalForce(in.kn, g.un, in.unp);
		M rare = M(tensionExceeded<T, M>(o.fn, in.an) | in.init);
		if (L.stepCohesionNow) rare = allLanes<M>();
		// the shear force (Mohr-Coulomb with adhesion, creep); a bond that slides breaks: rare
		const V3<T> fsRot  = rotateToPlane(in.fs0, g.orth, g.twist);
		const T     one    = splat<T>(1);
		const T     creepF = L.shear_creep ? one / (one + in.ks * g.dt / laneSelect(in.cv > splat<T>(0), in.cv, splat<T>(L.creep_viscosity))) : one;
		const T     tanPhi = laneSelect(M(in.noFriction & (in.as > splat<T>(0))), splat<T>(0), in.tanPhi);
		o.sf               = shearForce<T, M>(fsRot, g.shearInc, in.ks, creepF, o.fn, tanPhi, in.as);
		rare               = M(rare | (o.sf.slide & maskNot(in.broken) & in.fragile));
		o.rare             = rare;
		// the moments (on #2)
		const M  moments = L.always_use_moment_law ? in.moments : M(in.moments & maskNot(in.broken));
		Moments<T> m;
		if (!L.useIncrementalForm) m = { bendingMomentTotal(in.kr, x.bending), twistMomentTotal(in.ktw, x.twist) };
		else {
			V3<T> mt0, mb0;
			moments0(in, mt0, mb0);
			m = momentsIncremental(rotateToPlane(mb0, g.orth, g.twist), mt0, g.n, g.w2 - g.w1, g.dt, in.kr, in.ktw);
		}
		const T rmin = laneSelect(g.r2 < g.r1, g.r2, g.r1);  // (std::min)
		o.cb         = capMoment<T, M>(m.mb, in.maxRoll, momentLimit(in.maxRoll, rmin, o.fn));
		o.ct         = capScalar<T, M>(m.mt, in.maxTwist, momentLimit(in.maxTwist, rmin, o.fn));
		o.mslide     = M(moments & (o.cb.slide | o.ct.slide));
		o.mb         = laneSelect(moments, o.cb.m, V3<T>::zero());
		o.mtS        = laneSelect(moments, o.ct.m, splat<T>(0));
		o.mt         = laneSelect(moments, o.ct.m * g.n, V3<T>::zero());
		// the total form keeps the plastic rotation in the reference orientation of #2
		o.turn.turned = M {};
		if (!L.useIncrementalForm && laneBits(o.mslide))
			o.turn = plasticTurn<T, M>(laneSelect(o.mslide, plasticRotation(o.cb, o.ct, in.kr, in.ktw, g.n), V3<T>::zero()), g.n, x.init2, x.ori2, x.twist, x.bending);
		// the force on #1, the torques
		o.nf                = o.fn * g.n;
		o.fs                = o.sf.fs;
		const Wrench<T> w   = wrench(g.n, o.fn, o.fs, o.mb + o.mt, g.contactPoint - g.x1, g.contactPoint - g.x2);
		o.f = w.f, o.t1 = w.t1, o.t2 = w.t2;
		return o;
	}
	template <class T, class M> static YADE_ALWAYS_INLINE void store(const Rows<T>& p, const In<T>& in, const Out<T, M>& o) {
		p.put4(NF, o.nf.x, o.nf.y, o.nf.z, in.ks);  // (ks, tangensOfFrictionAngle and moment_bending.x in rows of four)
		p.put4(SF, o.fs.x, o.fs.y, o.fs.z, in.tanPhi);
		p.put4(MT, o.mt.x, o.mt.y, o.mt.z, o.mb.x);
		p.put2(MB + 1, o.mb.y, o.mb.z);
	}
	template <class T, class M> static YADE_ALWAYS_INLINE void storeGeom(const Rows<T>& g, const In<T>&, const Out<T, M>& o) {
		using R = fused::ScGeom6DRows;
		if (!laneBits(o.turn.turned)) return;
		g.put4(R::init2, o.turn.init2.v.x, o.turn.init2.v.y, o.turn.init2.v.z, o.turn.init2.w);
		g.put4(R::twist, o.turn.twist, o.turn.bending.x, o.turn.bending.y, o.turn.bending.z);
	}
	// the work of the slips (shear force, moments) and the elastic potential
	static constexpr EnergyTerm energyTerms[] = { { "plastDissip", false }, { "elastPotential", true } };
	template <class T, class M> static YADE_ALWAYS_INLINE void energies(const In<T>& in, const Out<T, M>& o, T* v, M* has) {
		using namespace cohfrict;
		const T shear = laneSelect(o.sf.slide, slipWork(in.ks, o.sf.trial, o.sf.fs), splat<T>(0));
		v[0]          = laneSelect(o.mslide, shear + (slipWork(in.kr, o.cb.trial, o.cb.m) + slipWorkScalar(in.ktw, o.ct.trial, o.ct.m)), shear);
		has[0]        = v[0] != splat<T>(0);
		v[1]          = cohfrict::elasticEnergy(in.kn, in.ks, in.kr, in.ktw, o.fn, o.fs, o.mb, o.mtS);
		has[1]        = allLanes<M>();
	}
	// the contacts compute leaves (rare): the general code, forces and energies added
	static bool applyRare(Law& L, ScGeom6D& g, CohFrictPhys& p, const FusedKernel::SphereArrays& a, Body::id_t id1, Body::id_t id2) {
		return L.applyGeneral(g, p, id1, id2, *a.bodies[id1]->state, *a.bodies[id2]->state, a.force, a.torque);
	}
};
YADE_FUSED_KERNEL(fused::SphereSphere6D, CohFrictKernel)

bool Law2_ScGeom6D_CohFrictPhys_CohesionMoment::apply(ScGeom6D& g, CohFrictPhys& p, Body::id_t id1, Body::id_t id2, const State& s1, const State& s2,
                                                      Vector3r* force, Vector3r* torque) {
	using K = CohFrictKernel;
	beginStep();
	if (K::fusable(*this)) {
		// the kernel's formulas on the contact's objects (as the fused kernels on the arrays)
		ContactGeom<Real> c;
		setBodies(c, S3(s1.pos), S3(s1.vel), S3(s1.angVel), S3(s2.pos), S3(s2.vel), S3(s2.angVel), NoShift {});
		c.n = S3(g.normal), c.contactPoint = S3(g.contactPoint), c.un = g.penetrationDepth, c.r1 = g.refR1, c.r2 = g.refR2;
		c.orth = S3(g.orthonormal_axis), c.twist = S3(g.twist_axis), c.shearInc = S3(g.shearInc), c.dt = scene->dt;
		const Rows<Real> rows { K::base(p) };
		const auto       in = K::load(rows);
		const auto       o  = K::compute<Real, bool>(*this, in, c, { g.twist, S3(g.bending), Q4<Real>(s2.ori), Q4<Real>(g.initialOrientation2) });
		if (!o.rare) {
			K::store(rows, in, o);
			K::storeGeom(Rows<Real> { g.normal.data() }, in, o);
			if (scene->trackEnergy) EnergySlots<K>::add(*scene, in, o);
			addTo(force[id1], o.f);
			subFrom(force[id2], o.f);
			addTo(torque[id1], o.t1);
			addTo(torque[id2], o.t2);
			return true;
		}
	}
	return applyGeneral(g, p, id1, id2, s1, s2, force, torque);
}

bool Law2_ScGeom6D_CohFrictPhys_CohesionMoment::applyGeneral(ScGeom6D& g, CohFrictPhys& p, Body::id_t id1, Body::id_t id2, const State& s1, const State& s2,
                                                             Vector3r* force, Vector3r* torque) {
	using namespace cohfrict;
	Scene&      sc = *scene;
	beginStep();
	// cohesion asked for (the Ip2's setCohesionNow in this step, or this contact's initCohesion); both materials must
	// allow it (CohFrictMat::isCohesive)
	if (stepCohesionNow || p.initCohesion) {
		p.initCohesion = false;
		auto* m1       = dynamic_cast<const CohFrictMat*>((*sc.bodies)[id1]->material.get());
		auto* m2       = dynamic_cast<const CohFrictMat*>((*sc.bodies)[id2]->material.get());
		if (m1 && m2 && m1->isCohesive && m2->isCohesive) Ip2_CohFrictMat_CohFrictMat_CohFrictPhys::bond(p, &g, *m1, *m2, stepIp2, &s1, &s2);
	}
	const bool trackEnergy = sc.trackEnergy;
	Real       dissip = 0, dissipTraced = 0;  // plastic work of this step: all of it (O.energy), what traceEnergy counts

	// normal force; tension beyond the strength: a contact without cohesion ends, a fragile bond breaks (and the
	// contact, pulled, ends), a ductile one yields (unp) until unpMax
	const Real un = g.penetrationDepth;
	Real       fn = normalForce(p.kn, un, p.unp);
	if (tensionExceeded(fn, p.normalAdhesion)) {
		if (p.cohesionBroken || p.fragile) {
			breakBond(p);
			return lost(p);
		}
		const Real unp = un + p.normalAdhesion / p.kn;  // kn (un - unp) = -a_n
		dissip += p.normalAdhesion * math::abs(unp - p.unp);
		p.unp = unp;
		fn    = -p.normalAdhesion;
		if (p.unpMax >= 0 && -p.unp > p.unpMax) {
			breakBond(p);
			return lost(p);
		}
	}

	// shear force (creep, Mohr-Coulomb with adhesion); a fragile bond that slides breaks
	const S3   n(g.normal), orth(g.orthonormal_axis), twistAxis(g.twist_axis);
	const S3   fsRot  = rotateToPlane(S3(p.shearForce), orth, twistAxis);
	const Real creepF = shear_creep ? Real(1) / (Real(1) + p.ks * sc.dt / creepViscosity(p)) : Real(1);
	const bool noFriction = p.cohesionDisablesFriction && p.shearAdhesion > 0;
	ShearForce<Real, bool> sf = shearForce(fsRot, S3(g.shearInc), p.ks, creepF, fn, noFriction ? Real(0) : p.tangensOfFrictionAngle, p.shearAdhesion);
	if (sf.slide && !p.cohesionBroken && p.fragile) {
		breakBond(p);
		if (fn < 0) return lost(p);  // (a tensile force is present: the contact is lost)
		sf = shearForce(fsRot, S3(g.shearInc), p.ks, creepF, fn, p.tangensOfFrictionAngle, Real(0));
	}
	if (sf.slide) {
		const Real w = slipWork(p.ks, sf.trial, sf.fs);
		dissip += w, dissipTraced += w;
	}

	// moments (on #2)
	S3         mb = S3::zero(), mt = S3::zero();
	Real       mtScalar = 0;
	const bool moments  = p.momentRotationLaw && (always_use_moment_law || !p.cohesionBroken);
	if (moments) {
		Moments<Real> m;
		if (!useIncrementalForm) {
			Real twist = g.twist;
			if (twist_creep) {
				// the elastic twist relaxes (implicit: twist / (1 + ktw dt/nu)); the creep goes to twistCreep (the
				// relative rotation is multiplied by it on the right, so a creep about n comes off the twist)
				const Real a     = p.ktw * sc.dt / creepViscosity(p);
				const Real delta = twist * a / (1 + a);
				g.twistCreep     = g.twistCreep * Quaternionr(AngleAxisr(-delta, g.normal));
				twist -= delta;
				g.twist = twist;
			}
			m = { bendingMomentTotal(p.kr, S3(g.bending)), twistMomentTotal(p.ktw, twist) };
		} else
			m = momentsIncremental(rotateToPlane(S3(p.moment_bending), orth, twistAxis), S3(p.moment_twist), n, S3(s2.angVel) - S3(s1.angVel), sc.dt, p.kr, p.ktw);
		const Real                rmin = std::min(g.refR1, g.refR2);
		CappedMoment<Real, bool>  cb   = capMoment(m.mb, p.maxRollPl, momentLimit(p.maxRollPl, rmin, fn));
		CappedScalar<Real, bool>  ct   = capScalar(m.mt, p.maxTwistPl, momentLimit(p.maxTwistPl, rmin, fn));
		if (cb.slide || ct.slide) {
			const Real w = slipWork(p.kr, cb.trial, cb.m) + slipWorkScalar(p.ktw, ct.trial, ct.m);
			dissip += w, dissipTraced += w;
			if (!useIncrementalForm) {
				// the total form keeps the plastic rotation in the reference: initialOrientation2 turned so that the
				// elastic rotation is the one of the capped moments (rotation vector changed by d, on the left of the
				// relative rotation: init2' = init2 ori2⁻¹ exp(-d) ori2)
				const PlasticTurn<Real, bool> t = plasticTurn(plasticRotation(cb, ct, p.kr, p.ktw, n), n, Q4<Real>(g.initialOrientation2), Q4<Real>(s2.ori), g.twist, S3(g.bending));
				if (t.turned) {
					g.initialOrientation2 = t.init2.quat();
					g.twist               = t.twist;
					t.bending.put(g.bending);
				}
			}
		}
		mb       = cb.m;
		mtScalar = ct.m;
		mt       = mtScalar * n;
	}

	// results, forces and torques, energies
	(fn * n).put(p.normalForce);
	sf.fs.put(p.shearForce);
	mb.put(p.moment_bending);
	mt.put(p.moment_twist);
	const S3           cp(g.contactPoint);
	const Wrench<Real> w = wrench(n, fn, sf.fs, mb + mt, cp - S3(s1.pos), cp - S3(s2.pos));
	addTo(force[id1], w.f);
	subFrom(force[id2], w.f);
	addTo(torque[id1], w.t1);
	addTo(torque[id2], w.t2);
	if (traceEnergy && dissipTraced != 0) {
		math::atomicAdd(plasticDissipationValue, dissipTraced);
	}
	if (trackEnergy) {
		if (dissip != 0) sc.energy->addDeferrable("plastDissip", dissip, false, plastSlot);
		sc.energy->addDeferrable("elastPotential", cohfrict::elasticEnergy(p.kn, p.ks, p.kr, p.ktw, fn, sf.fs, mb, mtScalar), true, elastSlot);
	}
	return true;
}

namespace {
	template <class F> Real sumOverContacts(const Scene* sc, F f) {
		Real e = 0;
		if (!sc) return e;
		for (auto& I : *sc->interactions) {
			if (!I->isReal()) continue;
			if (auto* p = dynamic_cast<const CohFrictPhys*>(I->phys.get())) e += f(*p);
		}
		return e;
	}
}
Real Law2_ScGeom6D_CohFrictPhys_CohesionMoment::normElastEnergy() const {
	return sumOverContacts(scene, [](const CohFrictPhys& p) { return cohfrict::springEnergy(p.normalForce.squaredNorm(), p.kn); });
}
Real Law2_ScGeom6D_CohFrictPhys_CohesionMoment::shearElastEnergy() const {
	return sumOverContacts(scene, [](const CohFrictPhys& p) { return cohfrict::springEnergy(p.shearForce.squaredNorm(), p.ks); });
}
Real Law2_ScGeom6D_CohFrictPhys_CohesionMoment::bendingElastEnergy() const {
	return sumOverContacts(scene, [](const CohFrictPhys& p) { return cohfrict::springEnergy(p.moment_bending.squaredNorm(), p.kr); });
}
Real Law2_ScGeom6D_CohFrictPhys_CohesionMoment::twistElastEnergy() const {
	return sumOverContacts(scene, [](const CohFrictPhys& p) { return cohfrict::springEnergy(p.moment_twist.squaredNorm(), p.ktw); });
}

}  // namespace yade
