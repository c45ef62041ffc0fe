#include "pkg/dem/FrictPhys.hpp"
#include "core/Scene.hpp"
#include "pkg/dem/Materials.hpp"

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

bool Law2_ScGeom_FrictPhys_CundallStrack::go(IGeom& ig, IPhys& ip, Interaction& I) {
	ScGeom&    geom = static_cast<ScGeom&>(ig);
	FrictPhys& phys = static_cast<FrictPhys&>(ip);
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
	if (sphericalBodies && size_t(std::max(I.id1, I.id2)) < F.size()) {
		// the InteractionLoop sized the container for all bodies
		const int      t = omp_get_thread_num();
		const Vector3r c = geom.normal.cross(force);
		F.addForceUnchecked(I.id1, force, t);
		F.addForceUnchecked(I.id2, -force, t);
		F.addTorqueUnchecked(I.id1, (geom.refR1 - Real(0.5) * un) * c, t);
		F.addTorqueUnchecked(I.id2, (geom.refR2 - Real(0.5) * un) * c, t);
		return true;
	}
	F.addForce(I.id1, force);
	F.addForce(I.id2, -force);
	if (sphericalBodies) {
		F.addTorque(I.id1, (geom.refR1 - Real(0.5) * un) * geom.normal.cross(force));
		F.addTorque(I.id2, (geom.refR2 - Real(0.5) * un) * geom.normal.cross(force));
	} else {
		const Body& b1 = *(*scene->bodies)[I.id1];
		const Body& b2 = *(*scene->bodies)[I.id2];
		F.addTorque(I.id1, (geom.contactPoint - b1.state->pos).cross(force));
		F.addTorque(I.id2, -(geom.contactPoint - b2.state->pos).cross(force));
	}
	return true;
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
