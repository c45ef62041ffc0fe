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

// The law on one contact; pos1/pos2 are the bodies' positions (used for the torques only without sphericalBodies).
inline bool Law2_ScGeom_FrictPhys_CundallStrack::apply(ScGeom& geom, FrictPhys& phys, Body::id_t id1, Body::id_t id2, const Vector3r* pos1,
                                                       const Vector3r* pos2, int thread) {
	if (geom.penetrationDepth < 0) {
		if (neverErase) {
			phys.shearForce  = Vector3r::Zero();
			phys.normalForce = Vector3r::Zero();
			return true;
		}
		return false;
	}
	const Real un    = geom.penetrationDepth;
	phys.normalForce = phys.kn * std::max(un, Real(0)) * geom.normal;
	// shear: bring the previous force into the current contact plane, then add the increment (§2.1.3, §2.1.4)
	Vector3r& shearForce = phys.shearForce;
	shearForce           = geom.rotate(shearForce);
	shearForce -= phys.ks * geom.shearInc;
	Real maxFs = phys.normalForce.squaredNorm() * math::pow2(phys.tangensOfFrictionAngle);
	if (shearForce.squaredNorm() > maxFs) {
		Real     ratio = std::sqrt(maxFs) / shearForce.norm();
		Vector3r trial = shearForce;
		shearForce *= ratio;
		if (scene->trackEnergy || traceEnergy) {
			Real dissip = (phys.ks > 0 ? (1 / phys.ks) * (trial - shearForce).dot(shearForce) : Real(0));
			if (traceEnergy) {
#pragma omp atomic
				plasticDissipationValue += dissip;
			}
			static thread_local int plastIx = -1;
			if (scene->trackEnergy) scene->energy->addThreadSafe("plastDissip", dissip, false, plastIx);
		}
	}
	if (scene->trackEnergy) {
		Real e = Real(0.5) * (phys.kn > 0 ? phys.normalForce.squaredNorm() / phys.kn : 0) + Real(0.5) * (phys.ks > 0 ? shearForce.squaredNorm() / phys.ks : 0);
		static thread_local int elastIx = -1;
		scene->energy->addThreadSafe("elastPotential", e, true, elastIx);
	}
	// force on #1; #2 gets the opposite
	Vector3r force = -phys.normalForce - shearForce;
	auto&    F     = scene->forces;
	if (size_t(std::max(id1, id2)) < F.size()) {
		// the InteractionLoop sized the container for all bodies
		F.addForceUnchecked(id1, force, thread);
		F.addForceUnchecked(id2, -force, thread);
		if (sphericalBodies) {
			const Vector3r c = geom.normal.cross(force);
			F.addTorqueUnchecked(id1, (geom.refR1 - Real(0.5) * un) * c, thread);
			F.addTorqueUnchecked(id2, (geom.refR2 - Real(0.5) * un) * c, thread);
		} else {
			F.addTorqueUnchecked(id1, (geom.contactPoint - *pos1).cross(force), thread);
			F.addTorqueUnchecked(id2, -(geom.contactPoint - *pos2).cross(force), thread);
		}
		return true;
	}
	F.addForce(id1, force);
	F.addForce(id2, -force);
	if (sphericalBodies) {
		F.addTorque(id1, (geom.refR1 - Real(0.5) * un) * geom.normal.cross(force));
		F.addTorque(id2, (geom.refR2 - Real(0.5) * un) * geom.normal.cross(force));
	} else {
		F.addTorque(id1, (geom.contactPoint - *pos1).cross(force));
		F.addTorque(id2, -(geom.contactPoint - *pos2).cross(force));
	}
	return true;
}

bool Law2_ScGeom_FrictPhys_CundallStrack::go(IGeom& ig, IPhys& ip, Interaction& I) {
	const Vector3r *pos1 = nullptr, *pos2 = nullptr;
	if (!sphericalBodies) pos1 = &(*scene->bodies)[I.id1]->state->pos, pos2 = &(*scene->bodies)[I.id2]->state->pos;
	return apply(static_cast<ScGeom&>(ig), static_cast<FrictPhys&>(ip), I.id1, I.id2, pos1, pos2, omp_get_thread_num());
}

namespace {
	// Ig2_Sphere_Sphere_ScGeom on a real contact, then the law: the same operations as the two go() calls
	bool sphereKernel(IGeomFunctor& ig2, LawFunctor& law, const LawFunctor::SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& ig, IPhys& ip) {
		ScGeom& g = static_cast<ScGeom&>(ig);
		static_cast<Ig2_Sphere_Sphere_ScGeom&>(ig2).update(g, a.rad[id1], a.rad[id2], KinRef(a.pos[id1], a.vel[id1], a.angVel[id1]),
		                                                   KinRef(a.pos[id2], a.vel[id2], a.angVel[id2]), Vector3r::Zero(), false);
		return static_cast<Law2_ScGeom_FrictPhys_CundallStrack&>(law).apply(g, static_cast<FrictPhys&>(ip), id1, id2, &a.pos[id1], &a.pos[id2], a.thread);
	}
}

LawFunctor::SphereContactKernel Law2_ScGeom_FrictPhys_CundallStrack::sphereContactKernel(const IGeomFunctor& ig2, const IGeom& g, const IPhys& p) const {
	if (&ig2.classInfo() == &Ig2_Sphere_Sphere_ScGeom::staticClassInfo() && &g.classInfo() == &ScGeom::staticClassInfo() &&
	    &p.classInfo() == &FrictPhys::staticClassInfo())
		return &sphereKernel;
	return nullptr;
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
