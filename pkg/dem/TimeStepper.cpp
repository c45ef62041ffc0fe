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

	Matrix3r flipCell(Scene& s, const Matrix3r& flip) {
		if (!s.isPeriodic || !s.cell) throw std::runtime_error("utils.flipCell: the scene is not periodic (O.periodic is False).");
		Cell&           c = *s.cell;
		Eigen::Matrix3i M = Eigen::Matrix3i::Identity();  // new base vectors: hSize · M
		if (flip == Matrix3r::Zero()) {
			// column operations h_j += k h_i, each taken only if it brings h_j nearer to axis j (so it ends): the
			// sine² of the angle between h_j and axis j, (|h_j|² - h_jj²)/|h_j|², decreases
			Matrix3r H   = c.hSize;
			auto     sin2 = [](const Vector3r& h, int j) { return (h.squaredNorm() - h[j] * h[j]) / h.squaredNorm(); };
			for (int pass = 0; pass < 64; pass++) {
				bool changed = false;
				for (int j = 0; j < 3; j++)
					for (int i = 0; i < 3; i++) {
						if (i == j || !(math::abs(H(i, i)) > 0)) continue;
						const Real k = -math::floor(H(i, j) / H(i, i) + Real(0.5));
						if (k == 0 || math::abs(k) > 1e6) continue;
						const Vector3r h = H.col(j) + k * H.col(i);
						if (!(sin2(h, j) < sin2(H.col(j), j) * (1 - 1e-12))) continue;
						H.col(j) = h;
						M.col(j) += int(k) * M.col(i);
						changed = true;
					}
				if (!changed) break;
			}
		} else {
			for (int i = 0; i < 3; i++)
				for (int j = 0; j < 3; j++) {
					if (i == j) {
						if (flip(i, j) != 0) throw ValueError("utils.flipCell: the flip's diagonal must be zero (each column j adds multiples of the other base vectors to base vector j).");
						continue;
					}
					if (!(math::abs(flip(i, j)) < 1e6) || flip(i, j) != math::floor(flip(i, j)))
						throw ValueError("utils.flipCell: the flip's entries must be integers (got " + std::to_string(static_cast<double>(flip(i, j))) + " at [" +
						                 std::to_string(i) + "," + std::to_string(j) + "]).");
					M(i, j) = int(flip(i, j));
				}
			if (M.determinant() != 1)
				throw ValueError("utils.flipCell: I + flip must have determinant 1 (the same lattice of cells, the same orientation); it has " +
				                 std::to_string(M.determinant()) + ".");
		}
		if (M == Eigen::Matrix3i::Identity()) return Matrix3r::Zero();
		const Matrix3r Mr = M.cast<Real>();
		// (the cell's motion in the last step too: the shift velocities stay those of the same images)
		c.hSize = c.hSize * Mr, c.prevHSize = c.prevHSize * Mr, c.shiftVelGrad = c.shiftVelGrad * Mr;
		c.update();
		// an interaction's image hSize·c is hSize' · M⁻¹c (M⁻¹ is an integer matrix: det M = 1, the adjugate)
		Eigen::Matrix3i Mi;
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++) {
				const int a = (j + 1) % 3, b = (j + 2) % 3, d = (i + 1) % 3, e = (i + 2) % 3;
				Mi(i, j) = M(a, d) * M(b, e) - M(a, e) * M(b, d);
			}
		for (auto& I : *s.interactions)
			I->cellDist = Mi * I->cellDist;
		Interaction::edits++;  // (what the contact loop cached of them)
		return Mr - Matrix3r::Identity();
	}

	Real kineticEnergy(const Scene& s, int* maxId) {
		Real e = 0, maxE = -1;
		// (in a periodic cell whose bodies follow its deformation, the fluctuating velocity: without the mean field)
		const Cell* cell = s.isPeriodic && s.cell && s.cell->homoDeform > 0 ? s.cell.get() : nullptr;
		for (auto& b : *s.bodies) {
			if (!b || !b->isDynamic() || b->isClumpMember()) continue;
			const State&   st = *b->state;
			const Vector3r v  = cell ? Cell::fluctuationVel(st.pos, st.vel, cell->velGrad, s.dt) : st.vel;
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
