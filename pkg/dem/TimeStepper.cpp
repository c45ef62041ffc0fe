#include "pkg/dem/TimeStepper.hpp"
#include "pkg/common/Shapes.hpp"
#include "pkg/dem/FrictPhys.hpp"
#include "pkg/dem/Materials.hpp"
#include "pkg/dem/NewtonIntegrator.hpp"

namespace yade {

YADE_ABSTRACT(TimeStepper)
YADE_PLUGIN(GlobalStiffnessTimeStepper)

Real GlobalStiffnessTimeStepper::computeCriticalDt() const {
	const auto&           bodies = scene->bodies->body;
	std::vector<Vector3r> K(bodies.size(), Vector3r::Zero()), R(bodies.size(), Vector3r::Zero());
	bool                  any = false;
	for (auto& I : *scene->interactions) {
		if (!I->isReal()) continue;
		auto* p = dynamic_cast<const NormShearPhys*>(I->phys.get());
		auto* g = dynamic_cast<const GenericSpheresContact*>(I->geom.get());
		if (!p || !g) continue;
		any = true;
		const Vector3r& n = g->normal;
		// translational stiffness on the diagonal (2.14): K_ii = Σ (kn - ks) n_i² + ks
		Vector3r kt = (p->kn - p->ks) * n.cwiseProduct(n) + Vector3r::Constant(p->ks);
		for (int side = 0; side < 2; side++) {
			Body::id_t id = side ? I->id2 : I->id1;
			if (size_t(id) >= bodies.size() || !bodies[id]) continue;
			K[id] += kt;
			// rotational stiffness from the shear spring at the branch length
			Real     l  = side ? g->refR2 : g->refR1;
			Vector3r kr = p->ks * l * l * (Vector3r::Ones() - n.cwiseProduct(n));
			R[id] += kr;
		}
	}
	if (!any) return std::numeric_limits<Real>::infinity();
	Real dt = std::numeric_limits<Real>::infinity();
	for (size_t i = 0; i < bodies.size(); i++) {
		const auto& b = bodies[i];
		if (!b || !b->isDynamic() || b->state->mass <= 0) continue;
		for (int k = 0; k < 3; k++) {
			if (K[i][k] > 0) dt = std::min(dt, math::sqrt(b->state->mass / K[i][k]));
			if (R[i][k] > 0 && b->state->inertia[k] > 0) dt = std::min(dt, math::sqrt(b->state->inertia[k] / R[i][k]));
		}
	}
	return math::sqrt(Real(2)) * dt;
}

void GlobalStiffnessTimeStepper::action() {
	Real crit = computeCriticalDt();
	Real dt;
	if (!math::isfinite(static_cast<double>(crit))) {
		// no contacts yet
		dt = defaultDt > 0 ? defaultDt : timestepSafetyCoefficient * shop::PWaveTimeStep(*scene);
		if (!math::isfinite(static_cast<double>(dt))) return;
	} else
		dt = timestepSafetyCoefficient * crit;
	if (maxDt > 0) dt = std::min(dt, maxDt);
	previousDt = dt;
	scene->dt  = dt;
}

namespace shop {
	Real PWaveTimeStep(const Scene& s) {
		Real dt = std::numeric_limits<Real>::infinity();
		for (auto& b : *s.bodies) {
			if (!b || !b->shape || !b->material) continue;
			auto* sph = dynamic_cast<const Sphere*>(b->shape.get());
			auto* em  = dynamic_cast<const ElastMat*>(b->material.get());
			if (!sph || !em) continue;
			Real density = b->state->mass / (Real(4) / 3 * math::pi * math::pow3(sph->radius));
			if (!(density > 0)) continue;
			if (!(em->young > 0))
				throw ValueError("PWaveTimeStep: body #" + std::to_string(b->id) + " has material " + (em->label.empty() ? "" : "'" + em->label + "' ") + "(id " +
				                 std::to_string(em->id) + ", " + em->getClassName() + ") with young=" + std::to_string(static_cast<double>(em->young)) +
				                 "; the P-wave time step needs a positive Young's modulus.");
			dt = std::min(dt, sph->radius / math::sqrt(em->young / density));
		}
		return dt;
	}

	Real unbalancedForce(Scene& s, bool useMaxForce) {
		s.forces.sync();
		Vector3r gravity = Vector3r::Zero();
		for (auto& e : s.engines)
			if (auto* n = dynamic_cast<NewtonIntegrator*>(e.get())) gravity = n->gravity;
		Real sumF = 0, maxF = 0;
		long nb   = 0;
		for (auto& b : *s.bodies) {
			if (!b || b->isClumpMember() || !b->isDynamic()) continue;
			Real f = (s.forces.totalForce(b->id) + b->state->mass * gravity).norm();
			maxF   = std::max(maxF, f);
			sumF += f;
			nb++;
		}
		Real meanF = nb ? sumF / nb : Real(0);
		Real sumC  = 0;
		long nc    = 0;
		for (auto& I : *s.interactions) {
			if (!I->isReal()) continue;
			auto* p = dynamic_cast<const NormShearPhys*>(I->phys.get());
			if (!p) continue;
			sumC += (p->normalForce + p->shearForce).norm();
			nc++;
		}
		Real meanC = nc ? sumC / nc : Real(0);
		return (useMaxForce ? maxF : meanF) / meanC;
	}

	Real kineticEnergy(const Scene& s, int* maxId) {
		Real e = 0, maxE = -1;
		// (in a periodic cell whose bodies follow its deformation, the fluctuating velocity: without the mean field)
		const Cell* cell = s.isPeriodic && s.cell && s.cell->homoDeform > 0 ? s.cell.get() : nullptr;
		for (auto& b : *s.bodies) {
			if (!b || !b->isDynamic() || b->isClumpMember()) continue;
			const State&   st = *b->state;
			const Vector3r v  = cell ? Cell::fluctuationVel(st.pos, st.vel, cell->velGrad) : st.vel;
			Real           E  = Real(0.5) * st.mass * v.squaredNorm();
			Vector3r     w  = b->isAspherical() ? Vector3r(st.ori.conjugate() * st.angVel) : st.angVel;
			E += Real(0.5) * w.dot(st.inertia.cwiseProduct(w));
			if (maxId && E > maxE) {
				maxE   = E;
				*maxId = b->id;
			}
			e += E;
		}
		return e;
	}
}

}  // namespace yade
