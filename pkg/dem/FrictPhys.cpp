#include "pkg/dem/FrictPhys.hpp"
#include "core/Scene.hpp"
#include "pkg/dem/FusedContact.hpp"
#include "pkg/dem/Materials.hpp"
#include "pkg/dem/ScGeom.hpp"

#include <omp.h>

namespace yade {

YADE_PLUGIN(MatchMaker)
YADE_ABSTRACT(NormPhys)
YADE_ABSTRACT(NormShearPhys)
YADE_PLUGIN(FrictPhys)
YADE_PLUGIN(RotStiffFrictPhys)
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
	p->tangensOfFrictionAngle = math::tan(frictionAngle);
	p->kn                     = kn ? (*kn)(m1.id, m2.id, Kn, Kn) : Kn;
	p->ks                     = ks ? (*ks)(m1.id, m2.id, Ks, Ks) : Ks;
	I.phys                    = p;
}

// The law's formulas (documentation: Law2_ScGeom_FrictPhys_CundallStrack), for one contact (T = Real: go()) or four
// (Lanes), shared by go() and the fused kernels (pkg/dem/FusedContact.hpp: this is the law's kernel description).
struct CundallStrackKernel {
	using Law  = Law2_ScGeom_FrictPhys_CundallStrack;
	using Phys = FrictPhys;
	// (the kernels compute spherical bodies' torques; traceEnergy's sum and neverErase's kept contacts are go()'s)
	static bool fusable(const Law& L) { return L.sphericalBodies && !L.traceEnergy && !L.neverErase; }
	// the rows: kn, normalForce, ks, shearForce, tangensOfFrictionAngle
	static Real*         base(FrictPhys& p) { return &p.kn; }
	static constexpr int KN = 0, NF = YADE_ROW_OFFSET(FrictPhys, kn, normalForce), KS = YADE_ROW_OFFSET(FrictPhys, kn, ks),
	                     SF = YADE_ROW_OFFSET(FrictPhys, kn, shearForce), TAN = YADE_ROW_OFFSET(FrictPhys, kn, tangensOfFrictionAngle);
	static_assert(NF == KN + 1 && KS == NF + 3 && SF == KS + 1 && TAN == SF + 3, "FrictPhys's rows: kn, normalForce, ks, shearForce, tangensOfFrictionAngle");
	template <class T> struct In {
		T     kn, ks, tanPhi;
		V3<T> fs0;  // the shear force of the previous step
	};
	template <class T> static YADE_ALWAYS_INLINE In<T> load(const Rows<T>& p) {
		In<T> in;
		p.get4(KS, in.ks, in.fs0.x, in.fs0.y, in.fs0.z);
		in.kn = p.get(KN), in.tanPhi = p.get(TAN);
		return in;
	}
	// the normal force fn = kn max(un, 0) n, the shear force fs brought into the contact plane and incremented
	// (§2.1.3, §2.1.4), cut to Coulomb's limit tan(phi)|fn| (slide; trial: the force before); f the force on #1, t1 and
	// t2 the torques of spherical bodies
	template <class T, class M> struct Out {
		V3<T> fn, fs, trial, f, t1, t2;
		M     slide, gone;
	};
	template <class T, class M> static YADE_ALWAYS_INLINE Out<T, M> compute(const Law&, const In<T>& in, const ContactGeom<T>& g) {
		Out<T, M> o;
		o.gone        = g.un < splat<T>(0);
		o.fn          = in.kn * laneMax0(g.un) * g.n;
		V3<T> fs      = rotateToPlane(in.fs0, g.orth, g.twist) - in.ks * g.shearInc;
		const T maxFs = dot(o.fn, o.fn) * (in.tanPhi * in.tanPhi);  // (math::pow2)
		const T fs2   = dot(fs, fs);
		o.slide       = fs2 > maxFs;
		o.trial       = fs;
		if constexpr (std::is_same_v<T, Real>) o.fs = o.slide ? fs * (laneSqrt(maxFs) / laneSqrt(fs2)) : fs;
		else o.fs = laneSelect(o.slide, fs * (laneSqrt(maxFs) / laneSqrt(fs2)), fs);
		o.f           = -o.fn - o.fs;
		const V3<T> c = cross(g.n, o.f);
		o.t1          = (g.r1 - splat<T>(0.5) * g.un) * c;
		o.t2          = (g.r2 - splat<T>(0.5) * g.un) * c;
		return o;
	}
	template <class T, class M> static YADE_ALWAYS_INLINE void store(const Rows<T>& p, const In<T>& in, const Out<T, M>& o) {
		p.put4(NF, o.fn.x, o.fn.y, o.fn.z, in.ks);  // (ks and tangensOfFrictionAngle written again: rows of four)
		p.put4(SF, o.fs.x, o.fs.y, o.fs.z, in.tanPhi);
	}
	// the work of a slip ((trial - fs)·fs / ks) and the elastic potential (½fn²/kn + ½fs²/ks)
	static constexpr EnergyTerm energyTerms[] = { { "plastDissip", false }, { "elastPotential", true } };
	template <class T> static YADE_ALWAYS_INLINE T slipWork(T ks, T slipDotFs) { return laneSelect(ks > 0, (Real(1) / ks) * slipDotFs, T {}); }
	template <class T, class M> static YADE_ALWAYS_INLINE void energies(const In<T>& in, const Out<T, M>& o, T* v, M* has) {
		v[0]   = slipWork(in.ks, dot(o.trial - o.fs, o.fs));
		has[0] = o.slide;
		v[1]   = splat<T>(0.5) * laneSelect(in.kn > 0, dot(o.fn, o.fn) / in.kn, T {}) + splat<T>(0.5) * laneSelect(in.ks > 0, dot(o.fs, o.fs) / in.ks, T {});
		has[1] = allLanes<M>();
	}
};
YADE_FUSED_KERNEL(fused::SphereSphere, CundallStrackKernel)
YADE_FUSED_KERNEL(fused::WallSphere, CundallStrackKernel)

// The law on one contact: the kernel's formulas, and the settings the kernels leave to it (pos1/pos2: the bodies'
// positions, read for the torques only without sphericalBodies); force/torque are the buffers to add to.
YADE_ALWAYS_INLINE bool Law2_ScGeom_FrictPhys_CundallStrack::apply(ScGeom& geom, FrictPhys& phys, Body::id_t id1, Body::id_t id2, const Vector3r* pos1,
                                                                   const Vector3r* pos2, Vector3r* force, Vector3r* torque) {
	using K = CundallStrackKernel;
	if (geom.penetrationDepth < 0) {
		if (neverErase) {
			phys.shearForce  = Vector3r::Zero();
			phys.normalForce = Vector3r::Zero();
			return true;
		}
		return false;
	}
	ContactGeom<Real> c;
	c.n = S3(geom.normal), c.un = geom.penetrationDepth, c.r1 = geom.refR1, c.r2 = geom.refR2;
	c.orth = S3(geom.orthonormal_axis), c.twist = S3(geom.twist_axis), c.shearInc = S3(geom.shearInc);
	const Rows<Real> p { K::base(phys) };
	const auto       in = K::load(p);
	const auto       o  = K::compute<Real, bool>(*this, in, c);
	if (traceEnergy && o.slide) {
		Real dissip = K::slipWork(in.ks, dot(o.trial - o.fs, o.fs));
		math::atomicAdd(plasticDissipationValue, dissip);
	}
	if (scene->trackEnergy) EnergySlots<K>::add(*scene, in, o);
	K::store(p, in, o);
	// force on #1; #2 gets the opposite
	if (sphericalBodies) {
		addTo(torque[id1], o.t1);
		addTo(torque[id2], o.t2);
	} else {
		const Vector3r f = o.f.vec();
		torque[id1] += (geom.contactPoint - *pos1).cross(f);
		torque[id2] += -(geom.contactPoint - *pos2).cross(f);
	}
	addTo(force[id1], o.f);
	subFrom(force[id2], o.f);
	return true;
}

bool Law2_ScGeom_FrictPhys_CundallStrack::go(IGeom& ig, IPhys& ip, Interaction& I) {
	const Vector3r *pos1 = nullptr, *pos2 = nullptr;
	if (!sphericalBodies) pos1 = &(*scene->bodies)[I.id1]->state->pos, pos2 = &(*scene->bodies)[I.id2]->state->pos;
	const ImageState image2(*scene, I, *(*scene->bodies)[I.id2]->state);  // (#2's image in a periodic cell)
	if (pos2) pos2 = &image2.get().pos;
	auto& F = scene->forces;
	F.grow(I.id1), F.grow(I.id2);
	const int t = omp_get_thread_num();
	if (t) F.markUnsynced();  // (relaxed atomic; the InteractionLoop marks it after its parallel region anyway)
	return apply(static_cast<ScGeom&>(ig), static_cast<FrictPhys&>(ip), I.id1, I.id2, pos1, pos2, F.forceData(t), F.torqueData(t));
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
