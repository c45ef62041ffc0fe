#include "pkg/dem/PeriControllers.hpp"
#include "core/Cell.hpp"
#include "core/Exceptions.hpp"
#include "core/Omega.hpp"
#include "pkg/dem/FrictPhys.hpp"
#include "pkg/dem/NewtonIntegrator.hpp"
#include "pkg/dem/ScGeom.hpp"
#include "pkg/dem/TimeStepper.hpp"

#include <algorithm>
#include <cmath>

namespace yade {

#if YADE_PERI_OWN_BOUNDARYCONTROLLER
YADE_PLUGIN(BoundaryController)
#endif
YADE_PLUGIN(PeriTriaxController)
YADE_PLUGIN(PeriIsoCompressor)

namespace peri {
	static Cell& cellOf(Scene& scene, const char* who) {
		if (!scene.isPeriodic || !scene.cell)
			throw std::runtime_error(std::string(who) + ": the scene is not periodic (set O.periodic=True; this engine controls the periodic cell).");
		return *scene.cell;
	}

	void stressAndStiffness(Scene& scene, Matrix3r& stress, Vector3r& stiff, const char* who) {
		Cell&             cell = cellOf(scene, who);
		const BodyContainer& bodies = *scene.bodies;
		stress = Matrix3r::Zero();
		stiff  = Vector3r::Zero();
		for (const auto& I : *scene.interactions) {
			if (!I->isReal()) continue;
			auto* ph = dynamic_cast<const NormShearPhys*>(I->phys.get());
			if (!ph || !bodies.exists(I->id1) || !bodies.exists(I->id2)) continue;
			Vector3r l = bodies[I->id1]->state->pos - bodies[I->id2]->state->pos;
			if (I->cellDist != Vector3i::Zero()) l -= cell.intrShiftPos(I->cellDist);
			stress += (ph->normalForce + ph->shearForce) * l.transpose();
			if (auto* g = dynamic_cast<const GenericSpheresContact*>(I->geom.get())) {
				const Vector3r& n = g->normal;
				for (int k = 0; k < 3; k++) stiff[k] += (ph->kn * n[k] * n[k] + ph->ks * (1 - n[k] * n[k])) * l[k] * l[k];
			}
		}
		const Real V = cell.volume;
		stress /= V;
		stiff /= V;
	}

	Vector3r maxBoundSpan(Scene& scene) {
		Vector3r span = Vector3r::Zero();
		for (const auto& b : *scene.bodies) {
			if (!b || !b->bound) continue;
			Vector3r d = b->bound->max - b->bound->min;
			for (int k = 0; k < 3; k++)
				if (std::isfinite(static_cast<double>(d[k]))) span[k] = std::max(span[k], d[k]);
		}
		return span;
	}

	void runHook(const std::string& cmd, const char* who) {
		if (cmd.empty()) return;
		auto& run = Omega::instance().runPythonCommand;
		if (!run) throw std::runtime_error(std::string(who) + ": no Python interpreter to run the doneHook '" + cmd + "'.");
		run(cmd, std::string(who) + ".doneHook");
	}

	// the strain rate that brings the cell's size s along an axis to no less than minSize in one step of dt
	static Real limitShrink(Real rate, Real s, Real minSize, Real dt) {
		if (rate >= 0 || !(minSize > 0)) return rate;
		const Real lowest = (minSize - s) / (s * dt);  // (1 + rate dt) s >= minSize
		return std::min(Real(0), std::max(rate, lowest));
	}
}

void PeriTriaxController::action() {
	const char* who = "PeriTriaxController";
	Cell&       cell = peri::cellOf(*scene, who);
	const Real  dt   = scene->dt;
	if (!(dt > 0)) throw std::runtime_error(std::string(who) + ": O.dt must be positive.");
	if (globUpdate < 1) throw ValueError(std::string(who) + ".globUpdate must be >= 1 (got " + std::to_string(globUpdate) + ").");
	for (int k = 0; k < 3; k++)
		if (!(maxStrainRate[k] >= 0) || !std::isfinite(static_cast<double>(goal[k])))
			throw ValueError(std::string(who) + ": maxStrainRate must be non-negative and goal finite (axis " + std::to_string(k) + ").");
	if (stressMask < 0 || stressMask > 7) throw ValueError(std::string(who) + ".stressMask must be in 0..7 (got " + std::to_string(stressMask) + ").");
	if (maxBodySpan == Vector3r::Zero()) maxBodySpan = peri::maxBoundSpan(*scene);
	if (dynCell && !(mass > 0)) {
		Real m = 0;
		for (const auto& b : *scene->bodies)
			if (b && !b->isClumpMember()) m += b->state->mass;
		if (!(m > 0)) throw ValueError(std::string(who) + ": dynCell needs a positive mass of the cell (set PeriTriaxController.mass; the bodies have none).");
		mass = m;
	}
	// the stress: from the interactions every globUpdate steps (every step with dynCell), else extrapolated by the
	// stiffness over the strain of the last step
	const bool update = dynCell || (scene->iter % globUpdate == 0) || stressTensor == Matrix3r::Zero();
	if (update) {
		peri::stressAndStiffness(*scene, stressTensor, stiff, who);
	} else {
		for (int k = 0; k < 3; k++) stressTensor(k, k) += stiff[k] * strainRate[k] * dt;
	}
	for (int k = 0; k < 3; k++) {
		stress[k] = stressTensor(k, k);
		strain[k] = math::log(cell.trsf(k, k));
	}
	// the strain still to come before the rate set now applies: when NewtonIntegrator ran before this engine in this
	// step, the cell's next step takes its velGrad (this engine's previous rate), the new rate only the step after
	bool newtonBefore = false;
	for (const auto& e : scene->engines) {
		if (e.get() == this) break;
		if (dynamic_cast<NewtonIntegrator*>(e.get())) newtonBefore = true;
	}
	Vector3r pendingStrain = Vector3r::Zero();
	if (newtonBefore)
		for (int k = 0; k < 3; k++) pendingStrain[k] = math::log(1 + cell.velGrad(k, k) * dt);
	// the new rate of each axis
	bool allReached = true;
	Matrix3r L = cell.nextVelGrad;
	for (int k = 0; k < 3; k++) {
		Real rate;
		if (stressMask & (1 << k)) {
			const Real err = goal[k] - stress[k];
			if (math::abs(err) > std::max(absStressTol, relStressTol * math::abs(goal[k]))) allReached = false;
			if (dynCell) {
				// the boundary's equation of motion: (goal − σ)·A outwards on a mass m, A = V/size, moving at rate·size
				const Real s = cell.size[k];
				Real       dRate = err * cell.volume / (mass * s * s) * dt;
				if (dRate * strainRate[k] > 0) dRate *= (1 - growDamping);  // (non-viscous damping of the cell's motion)
				rate = strainRate[k] + dRate;
			} else if (stiff[k] > 0) {
				rate = (1 - growDamping) * err / (stiff[k] * dt);
			} else {
				rate = (err > 0 ? 1 : -1) * maxStrainRate[k];  // no contact along it: at the largest rate
			}
		} else {
			const Real err = goal[k] - strain[k];
			if (math::abs(err) > 1e-6 * std::max(Real(1), math::abs(goal[k]))) allReached = false;
			// reaching it in the cell's step where this rate applies, after the pending one (unless limited)
			rate = (math::exp(err - pendingStrain[k]) - 1) / dt;
		}
		rate = std::max(-maxStrainRate[k], std::min(maxStrainRate[k], rate));
		rate = peri::limitShrink(rate, cell.size[k], 2.1 * maxBodySpan[k], dt);
		L(k, k) = rate;
		prevGrow[k]   = strainRate[k];
		strainRate[k] = rate;
	}
	cell.setVelGrad(L);
	externalWork += cell.volume * dt * (stressTensor(0, 0) * strainRate[0] + stressTensor(1, 1) * strainRate[1] + stressTensor(2, 2) * strainRate[2]);
	if (update || scene->iter % globUpdate == 0) currUnbalanced = shop::unbalancedForce(*scene, false);
	if (allReached && (currUnbalanced < maxUnbalanced) && scene->iter % globUpdate == 0) peri::runHook(doneHook, who);
}

void PeriIsoCompressor::action() {
	const char* who = "PeriIsoCompressor";
	Cell&       cell = peri::cellOf(*scene, who);
	const Real  dt   = scene->dt;
	if (stresses.empty()) throw ValueError(std::string(who) + ".stresses is empty (give the stresses to reach, e.g. [-1e4, -1e5]).");
	if (globalUpdateInt < 1) throw ValueError(std::string(who) + ".globalUpdateInt must be >= 1.");
	if (!(dt > 0)) throw std::runtime_error(std::string(who) + ": O.dt must be positive.");
	if (state < 0) state = 0;
	if (size_t(state) >= stresses.size()) return;  // the series is done
	if (charLen <= 0) {
		Real sum = 0;
		int  n   = 0;
		for (const auto& b : *scene->bodies)
			if (b && b->bound) {
				const Vector3r d = b->bound->max - b->bound->min;
				if (d.allFinite()) sum += d.minCoeff(), n++;
			}
		if (!(n > 0 && sum > 0)) throw ValueError(std::string(who) + ".charLen must be positive (something like the mean particle diameter).");
		charLen = sum / n;
	}
	if (maxSpan <= 0) maxSpan = peri::maxBoundSpan(*scene).maxCoeff();
	const Real goal = stresses[state];
	const bool update = scene->iter % globalUpdateInt == 0 || stiffCmp == Vector3r::Zero();
	if (update) {
		Matrix3r S;
		Vector3r stiff;
		peri::stressAndStiffness(*scene, S, stiff, who);
		sigmaCmp = S.diagonal();
		stiffCmp = stiff;
		currUnbalanced = shop::unbalancedForce(*scene, false);
	} else {
		for (int k = 0; k < 3; k++) sigmaCmp[k] += stiffCmp[k] * rate[k] * dt;
	}
	sigma = sigmaCmp.sum() / 3;
	// the rate: the stiffness's estimate of what reaches the goal, damped, and at most a hundredth of charLen of the
	// cell's size change per step
	Matrix3r L = cell.nextVelGrad;
	const Real meanStiff = stiffCmp.sum() / 3;
	for (int k = 0; k < 3; k++) {
		const Real s   = cell.size[k];
		const Real err = keepProportions ? goal - sigma : goal - sigmaCmp[k];
		const Real K   = keepProportions ? meanStiff : stiffCmp[k];
		const Real maxRate = .01 * charLen / (s * dt);
		Real       r       = K > 0 ? .5 * err / (K * dt) : (err > 0 ? 1 : -1) * maxRate;
		r = std::max(-maxRate, std::min(maxRate, r));
		r = peri::limitShrink(r, s, 2.1 * maxSpan, dt);
		rate[k] = r;
		L(k, k) = r;
	}
	cell.setVelGrad(L);
	if (update && math::abs(sigma - goal) < 1e-3 * math::abs(goal) && currUnbalanced < maxUnbalanced) {
		state++;
		if (size_t(state) >= stresses.size()) {
			for (int k = 0; k < 3; k++) L(k, k) = 0;
			cell.setVelGrad(L);
			peri::runHook(doneHook, who);
		}
	}
}

}  // namespace yade
