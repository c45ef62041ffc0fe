#include "pkg/dem/Triaxial.hpp"
#include "core/Omega.hpp"
#include "pkg/common/Shapes.hpp"
#include "pkg/dem/FrictPhys.hpp"
#include "pkg/dem/Materials.hpp"
#include "pkg/dem/TimeStepper.hpp"

#include <algorithm>
#include <iostream>
#include <sstream>

namespace yade {

YADE_ABSTRACT(BoundaryController)
YADE_PLUGIN(TriaxialStressController)
YADE_PLUGIN(ThreeDTriaxialEngine)
YADE_PLUGIN(TriaxialCompressionEngine)
YADE_PLUGIN(UniaxialStrainer)
YADE_PLUGIN(TriaxialStateRecorder)

namespace {
	const char* const wallAttr[6] = { "wall_left_id", "wall_right_id", "wall_bottom_id", "wall_top_id", "wall_back_id", "wall_front_id" };
	// the inward direction of each wall along its axis: the walls on the negative side push towards +, the others -
	inline Real inward(int wall) { return wall % 2 == 0 ? Real(1) : Real(-1); }
	std::string num(Real v) {
		std::ostringstream o;
		o << static_cast<double>(v);
		return o.str();
	}
	// asks the loop to stop after this step (from O.step() there is nothing to stop)
	void stopSimulation() {
		Omega& o = Omega::instance();
		if (o.inLoopThread()) o.pause();
	}
	bool isSphere(const Body& b) { return b.shape && dynamic_cast<const Sphere*>(b.shape.get()); }
}

// ---------------------------------------------------------------- TriaxialStressController

std::array<Body::id_t, 6> TriaxialStressController::wallIds() const {
	const std::array<Body::id_t, 6> ids { wall_left_id, wall_right_id, wall_bottom_id, wall_top_id, wall_back_id, wall_front_id };
	const BodyContainer&            bodies = *scene->bodies;
	const std::string               cls    = getClassName();
	for (int i = 0; i < 6; i++) {
		if (!bodies.exists(ids[i]))
			throw IndexError(cls + "." + wallAttr[i] + "=" + std::to_string(ids[i]) + ": there is no such body (the scene has " + std::to_string(bodies.size()) +
			                 " body slots). The controller moves six walls around the packing (utils.aabbWalls); set the wall_*_id attributes to their ids (the defaults 0...5 fit walls appended before the spheres).");
		const Body& b = *bodies[ids[i]];
		if (!b.shape) throw ValueError(cls + "." + wallAttr[i] + "=" + std::to_string(ids[i]) + ": the body has no shape; a wall (a Box) is needed.");
		if (isSphere(b))
			throw ValueError(cls + "." + wallAttr[i] + "=" + std::to_string(ids[i]) + ": body #" + std::to_string(ids[i]) +
			                 " is a Sphere, not a wall. The default ids (0...5) need the six walls (utils.aabbWalls) appended before the spheres; otherwise set the wall_*_id attributes.");
		for (int j = 0; j < i; j++)
			if (ids[j] == ids[i])
				throw ValueError(cls + "." + wallAttr[i] + " and " + wallAttr[j] + " are both " + std::to_string(ids[i]) + ": the six walls must be distinct bodies.");
	}
	return ids;
}

bool TriaxialStressController::activated(int wall) const {
	switch (wall) {
		case wall_left: return wall_left_activated;
		case wall_right: return wall_right_activated;
		case wall_bottom: return wall_bottom_activated;
		case wall_top: return wall_top_activated;
		case wall_back: return wall_back_activated;
		default: return wall_front_activated;
	}
}

Vector3r TriaxialStressController::stress(int id) const {
	if (id < 0 || id > 5)
		throw IndexError(getClassName() + ".stress(" + std::to_string(id) + "): the boundaries are numbered 0...5 (left, right, bottom, top, back, front: the order of the default wall ids).");
	return size_t(id) < wallStress.size() ? wallStress[id] : Vector3r::Zero();
}

Real TriaxialStressController::halfThickness(const Body& b, int axis) const {
	if (thickness >= 0) return thickness / 2;
	if (auto* box = dynamic_cast<const Box*>(b.shape.get())) return (b.state->ori.toRotationMatrix().cwiseAbs() * box->extents)[axis];
	return 0;
}

void TriaxialStressController::computeParticlesVolume() {
	Real v = 0;
	for (const auto& b : *scene->bodies) {
		if (!b || !isSphere(*b)) continue;
		bool dynamic = b->isDynamic();
		if (b->isClumpMember()) dynamic = scene->bodies->exists(b->clumpId) && (*scene->bodies)[b->clumpId]->isDynamic();
		if (!dynamic) continue;
		v += Real(4) / 3 * math::pi * math::pow3(static_cast<const Sphere&>(*b->shape).radius);
	}
	particlesVol = v;
}

void TriaxialStressController::measure(const std::array<Body::id_t, 6>& ids) {
	const BodyContainer& bodies = *scene->bodies;
	scene->forces.sync();
	Vector3r L;
	for (int k = 0; k < 3; k++) {
		const Body& lo = *bodies[ids[2 * k]];
		const Body& hi = *bodies[ids[2 * k + 1]];
		L[k]           = (hi.state->pos[k] - halfThickness(hi, k)) - (lo.state->pos[k] + halfThickness(lo, k));
		if (!(L[k] > 0))
			throw std::runtime_error(getClassName() + ": the walls " + wallAttr[2 * k] + "=" + std::to_string(ids[2 * k]) + " (at " + num(lo.state->pos[k]) + ") and " +
			                   wallAttr[2 * k + 1] + "=" + std::to_string(ids[2 * k + 1]) + " (at " + num(hi.state->pos[k]) + ") along axis " + std::to_string(k) +
			                   " leave no room between them (size " + num(L[k]) + "); the walls must enclose the packing, the lower one first.");
	}
	width = L[0], height = L[1], depth = L[2];
	if (!initialized) {
		if (!(width0 > 0)) width0 = width;
		if (!(height0 > 0)) height0 = height;
		if (!(depth0 > 0)) depth0 = depth;
	}
	const Vector3r L0(width0, height0, depth0);
	wallStress.resize(6);
	Real sum = 0;
	for (int i = 0; i < 6; i++) {
		const int  k    = i / 2;
		const Real area = L[(k + 1) % 3] * L[(k + 2) % 3];
		wallStress[i]   = inward(i) * scene->forces.getForce(ids[i]) / area;
		sum += wallStress[i][k];
	}
	meanStress           = sum / 6;
	const Vector3r prevE = strainVec;
	for (int k = 0; k < 3; k++)
		strainVec[k] = L0[k] > 0 ? math::log(L[k] / L0[k]) : Real(0);
	strainRateVec    = initialized && scene->dt > 0 ? Vector3r((strainVec - prevE) / scene->dt) : Vector3r::Zero();
	volumetricStrain = strainVec.sum();
	boxVol           = L[0] * L[1] * L[2];
	porosityVal      = (boxVol - particlesVol) / boxVol;
	// work of the boundaries on the sample: the wall's force on the sample (the reaction) along its displacement
	if (wallPrevPos.size() == 6 && initialized)
		for (int i = 0; i < 6; i++)
			externalWork += -scene->forces.getForce(ids[i]).dot(bodies[ids[i]]->state->pos - wallPrevPos[i]);
	wallPrevPos.resize(6);
	for (int i = 0; i < 6; i++)
		wallPrevPos[i] = bodies[ids[i]]->state->pos;
	// per-axis velocity limits, proportional to the sizes: walls at their limits strain the sample isotropically
	for (int k = 0; k < 3; k++)
		maxVel[k] = max_vel * L[k] / L[1];
}

void TriaxialStressController::updateStiffness(const std::array<Body::id_t, 6>& ids) {
	// one pass over the ids of the interactions (InteractionContainer::hot, contiguous), the objects read only for the
	// walls' own: cheaper than the walls' adjacency (withBody sorts and copies its lists)
	wallStiffness.assign(6, Real(0));
	const InteractionContainer& ic   = *scene->interactions;
	const auto&                 hot  = ic.hot;
	const size_t                n    = std::min(hot.size(), ic.interaction.size());
	const Body::id_t            lo   = *std::min_element(ids.begin(), ids.end()), hi = *std::max_element(ids.begin(), ids.end());
	for (size_t j = 0; j < n; j++) {
		const Body::id_t a = hot[j].id1, b = hot[j].id2;
		if ((a < lo || a > hi) && (b < lo || b > hi)) continue;
		for (int i = 0; i < 6; i++) {
			if (a != ids[i] && b != ids[i]) continue;
			const Interaction& I = *ic.interaction[j];
			if (I.isReal())
				if (auto* p = dynamic_cast<const NormPhys*>(I.phys.get())) wallStiffness[i] += p->kn;
		}
	}
}

void TriaxialStressController::controlInternalStress() {
	const Real target = (goal1 + goal2 + goal3) / 3;
	const Real sigma  = meanStress;
	// the packing's response to a growth of all radii by the factor m: each contact's overlap grows by (m-1) times
	// its branch (the distance of the centres; a sphere's radius against a wall), so the mean stress changes by
	// -(m-1) S with S = sum(kn l^2) / (3 V)
	const BodyContainer& bodies = *scene->bodies;
	Real                 S      = 0;
	for (const auto& I : *scene->interactions) {
		if (!I->isReal()) continue;
		auto* p = dynamic_cast<const NormPhys*>(I->phys.get());
		if (!p || !bodies.exists(I->id1) || !bodies.exists(I->id2)) continue;
		const Body &a = *bodies[I->id1], &b = *bodies[I->id2];
		Real        l2;
		if (isSphere(a) && isSphere(b)) l2 = (a.state->pos - b.state->pos).squaredNorm();
		else if (isSphere(a)) l2 = math::pow2(static_cast<const Sphere&>(*a.shape).radius);
		else if (isSphere(b)) l2 = math::pow2(static_cast<const Sphere&>(*b.shape).radius);
		else continue;
		S += p->kn * l2;
	}
	S /= 3 * boxVol;
	if (!fineGrowth && target != 0 && (target < 0 ? sigma <= target : sigma >= target)) fineGrowth = true;
	const Real cap = std::max(Real(1), fineGrowth ? finalMaxMultiplier : maxMultiplier);
	Real       m;
	if (S > 0) m = 1 + (1 - stressDamping) * (sigma - target) / S;
	else m = sigma > target ? cap : (sigma < target ? 1 / cap : Real(1));
	m                  = std::min(cap, std::max(1 / cap, m));
	previousStress     = sigma;
	previousMultiplier = m;
	if (m == 1) return;
	const Real m3 = m * m * m, m5 = m3 * m * m;
	for (const auto& b : *scene->bodies) {
		if (!b || !b->isDynamic() || b->isClumpMember() || !isSphere(*b)) continue;
		static_cast<Sphere&>(*b->shape).radius *= m;
		b->state->mass *= m3;
		b->state->inertia *= m5;
	}
	Shape::edits++;  // (the bounds are stale: the collider runs at its next step)
	computeParticlesVolume();
	porosityVal = (boxVol - particlesVol) / boxVol;
}

void TriaxialStressController::controllerStep(bool smoothRates) {
	const auto ids = wallIds();
	auto&      bodies = *scene->bodies;
	if (!initialized) {
		// the walls are boundaries: moved by the velocity this engine (or the user) gives them, not by forces
		for (const Body::id_t id : ids)
			bodies[id]->setDynamic(false);
		computeParticlesVolume();
	}
	if (updatePorosity) {
		computeParticlesVolume();
		updatePorosity = false;
	}
	measure(ids);
	if (!initialized || stiffnessUpdateInterval <= 1 || scene->iter % stiffnessUpdateInterval == 0) updateStiffness(ids);
	initialized   = true;
	const Real dt = scene->dt;
	if (internalCompaction) {
		for (int i = 0; i < 6; i++)
			if (activated(i)) bodies[ids[i]]->state->vel = Vector3r::Zero(), bodies[ids[i]]->state->angVel = Vector3r::Zero();
		if (radiusControlInterval <= 1 || scene->iter % radiusControlInterval == 0) controlInternalStress();
		return;
	}
	const Vector3r L(width, height, depth);
	for (int k = 0; k < 3; k++) {
		const bool stressCtl = stressMask & (1 << k);
		const int  nAct      = int(activated(2 * k)) + int(activated(2 * k + 1));
		if (!stressCtl) imposedRate[k] = smoothRates ? goal(k) - (goal(k) - imposedRate[k]) * strainDamping : goal(k);
		for (int i = 2 * k; i < 2 * k + 2; i++) {
			if (!activated(i)) continue;
			Real v;
			if (stressCtl) {
				// displacement towards the inside that cancels the error of the wall's stress with the contacts'
				// stiffness, damped, limited to the axis' maximum velocity
				const Real sigma = wallStress[i][k], target = goal(k);
				const Real area  = L[(k + 1) % 3] * L[(k + 2) % 3];
				const Real vmax  = maxWallVelocity(k);
				Real       d;
				if (wallStiffness[i] > 0) d = (1 - stressDamping) * (sigma - target) * area / wallStiffness[i];
				else d = math::isfinite(vmax) ? (sigma > target ? vmax * dt : (sigma < target ? -vmax * dt : Real(0))) : Real(0);
				d = std::min(vmax * dt, std::max(-vmax * dt, d));
				v = dt > 0 ? inward(i) * d / dt : Real(0);
			} else
				v = -inward(i) * imposedRate[k] * L[k] / nAct;  // (extension: outwards)
			State& st = *bodies[ids[i]]->state;
			st.vel    = Vector3r::Zero();
			st.vel[k] = v;
			st.angVel = Vector3r::Zero();
		}
	}
}

void TriaxialStressController::action() { controllerStep(true); }

// ---------------------------------------------------------------- friction changes of the deprecated engines

namespace {
	void assignFriction(Scene& scene, Real frictionDegree) {
		const Real angle  = frictionDegree * math::pi / 180;
		auto&      bodies = *scene.bodies;
		for (const auto& b : bodies)
			if (b && b->isDynamic())
				if (auto* m = dynamic_cast<FrictMat*>(b->material.get())) m->frictionAngle = angle;
		for (const auto& I : *scene.interactions) {
			if (!I->isReal() || !bodies.exists(I->id1) || !bodies.exists(I->id2)) continue;
			auto* p  = dynamic_cast<FrictPhys*>(I->phys.get());
			auto* m1 = dynamic_cast<const FrictMat*>(bodies[I->id1]->material.get());
			auto* m2 = dynamic_cast<const FrictMat*>(bodies[I->id2]->material.get());
			if (p && m1 && m2) p->tangensOfFrictionAngle = math::tan(std::min(m1->frictionAngle, m2->frictionAngle));
		}
	}
}

// ---------------------------------------------------------------- ThreeDTriaxialEngine

void ThreeDTriaxialEngine::setContactProperties(Real frictionDegree) { assignFriction(*scene, frictionDegree); }

Real ThreeDTriaxialEngine::maxWallVelocity(int axis) const {
	// a stress-controlled wall moves at most as fast as the axis' strain rate would move it (if one is given)
	const Real rate = axis == 0 ? strainRate1 : (axis == 1 ? strainRate2 : strainRate3);
	const Real L    = axis == 0 ? width : (axis == 1 ? height : depth);
	return rate != 0 ? Real(0.5) * math::abs(rate) * L : maxVel[axis];
}

void ThreeDTriaxialEngine::action() {
	if (!initialized && updateFrictionAngle) setContactProperties(frictionAngleDegree);
	const bool ctl[3] = { stressControl_1, stressControl_2, stressControl_3 };
	Real*      target[3] = { &strainRate1, &strainRate2, &strainRate3 };
	Real*      current[3] = { &currentStrainRate1, &currentStrainRate2, &currentStrainRate3 };
	stressMask           = 0;
	for (int k = 0; k < 3; k++) {
		if (ctl[k]) {
			stressMask |= 1 << k;
			continue;
		}
		// (1-damping)(target-current) added at each step; >0 compression, the controller's goal is a true strain rate
		*current[k] += (1 - strainDamping) * (*target[k] - *current[k]);
		setGoal(k, -*current[k]);
	}
	controllerStep(false);
	if (computeStressStrainInterval <= 1 || scene->iter % computeStressStrainInterval == 0) UnbalancedForce = shop::unbalancedForce(*scene, false);
}

// ---------------------------------------------------------------- TriaxialCompressionEngine

void TriaxialCompressionEngine::setContactProperties(Real frictionDegree) { assignFriction(*scene, frictionDegree); }

int TriaxialCompressionEngine::loadingAxis() const {
	int ax = 1;
	translationAxis.cwiseAbs().maxCoeff(&ax);
	return ax;
}

void TriaxialCompressionEngine::enterState(int state) {
	if (state == STATE_ISO_COMPACTION && fixedPoroCompaction) state = STATE_FIXED_POROSITY_COMPACTION;
	if (state < STATE_ISO_COMPACTION || state > STATE_LIMBO)
		throw ValueError("TriaxialCompressionEngine.currentState=" + std::to_string(state) +
		                 ": the states are 1 (isotropic compaction), 2 (isotropic unloading), 3 (triaxial loading), 4 (fixed-porosity compaction), 5 (limbo).");
	currentState = previousState = state;
	stateEntered                 = true;
	const int ax                 = loadingAxis();
	switch (state) {
		case STATE_ISO_COMPACTION:
			sigma_iso  = sigmaIsoCompaction;
			stressMask = 7;
			break;
		case STATE_ISO_UNLOADING:
			sigma_iso          = sigmaLateralConfinement;
			internalCompaction = false;
			stressMask         = 7;
			break;
		case STATE_TRIAX_LOADING:
			internalCompaction = false;
			if (frictionAngleDegree > 0) setContactProperties(frictionAngleDegree);
			sigma_iso  = sigmaLateralConfinement;
			stressMask = 7 & ~(1 << ax);
			// strains of the loading are counted from its start
			width0 = width, height0 = height, depth0 = depth;
			strainVec           = Vector3r::Zero();
			uniaxialEpsilonCurr = 0;
			break;
		case STATE_FIXED_POROSITY_COMPACTION:
			internalCompaction = false;
			stressMask         = 0;
			break;
		case STATE_LIMBO:
			internalCompaction = false;
			stressMask         = 0;
			goal1 = goal2 = goal3 = 0;
			imposedRate           = Vector3r::Zero();
			if (autoStopSimulation) stopSimulation();
			break;
	}
	previousSigmaIso = sigma_iso;
	for (int k = 0; k < 3; k++)
		if (stressMask & (1 << k)) setGoal(k, sigma_iso);
}

void TriaxialCompressionEngine::action() {
	if (warn < 1) {
		std::cerr << "TriaxialCompressionEngine is deprecated, please switch to TriaxialStressController if you expect long term support." << std::endl;
		warn = 1;
	}
	if (!stateEntered || currentState != previousState) enterState(currentState);
	const int ax = loadingAxis();
	// sigma_iso changed by the user: the stress-controlled axes take it
	const bool isoState = currentState == STATE_ISO_COMPACTION || currentState == STATE_ISO_UNLOADING;
	if (sigma_iso != previousSigmaIso || isAxisymmetric || isoState) {
		for (int k = 0; k < 3; k++)
			if (stressMask & (1 << k)) setGoal(k, sigma_iso);
		previousSigmaIso = sigma_iso;
	}
	if (currentState == STATE_TRIAX_LOADING) {
		currentStrainRate = strainRate - (strainRate - currentStrainRate) * strainDamping;
		setGoal(ax, -currentStrainRate);  // (>0 compresses; the controller's goal is a true strain rate)
	} else if (currentState == STATE_FIXED_POROSITY_COMPACTION) {
		for (int k = 0; k < 3; k++)
			setGoal(k, -strainRate);
	}
	controllerStep(false);
	switch (currentState) {
		case STATE_TRIAX_LOADING: {
			uniaxialEpsilonCurr = strainVec[ax];
			maxStress           = std::max(maxStress, math::abs(Real(0.5) * (wallStress[2 * ax][ax] + wallStress[2 * ax + 1][ax])));
			if (math::abs(uniaxialEpsilonCurr) >= epsilonMax) enterState(STATE_LIMBO);
			break;
		}
		case STATE_FIXED_POROSITY_COMPACTION:
			if (porosityVal <= fixedPorosity) enterState(autoCompressionActivation ? STATE_TRIAX_LOADING : STATE_LIMBO);
			break;
		case STATE_ISO_COMPACTION:
		case STATE_ISO_UNLOADING:
			if (testEquilibriumInterval <= 1 || scene->iter % testEquilibriumInterval == 0) {
				UnbalancedForce = shop::unbalancedForce(*scene, false);
				// stable (a NaN, no contact at all, is not) and at the prescribed mean stress within 1 %
				const bool stable = UnbalancedForce <= StabilityCriterion && math::abs(meanStress - sigma_iso) <= Real(0.01) * math::abs(sigma_iso);
				if (!stable) break;
				if (currentState == STATE_ISO_COMPACTION && autoUnload && sigmaLateralConfinement != sigmaIsoCompaction) enterState(STATE_ISO_UNLOADING);
				else enterState(autoCompressionActivation ? STATE_TRIAX_LOADING : STATE_LIMBO);
			}
			break;
		default: break;
	}
}

// ---------------------------------------------------------------- UniaxialStrainer

void UniaxialStrainer::action() {
	if (!active) return;
	auto&       bodies = *scene->bodies;
	const Real  dt     = scene->dt;
	if (needsInit) {
		if (axis < 0 || axis > 2) throw ValueError("UniaxialStrainer.axis=" + std::to_string(axis) + ": must be 0, 1 or 2.");
		if (posIds.empty() || negIds.empty()) throw ValueError("UniaxialStrainer: posIds and negIds must both name bodies (the two ends of the specimen).");
		for (const auto* v : { &posIds, &negIds })
			for (int id : *v)
				if (!bodies.exists(id))
					throw IndexError(std::string("UniaxialStrainer.") + (v == &posIds ? "posIds" : "negIds") + ": body #" + std::to_string(id) + " does not exist.");
		if (!(crossSectionArea > 0)) throw ValueError("UniaxialStrainer.crossSectionArea must be given explicitly (a positive area perpendicular to the axis), not " + num(crossSectionArea) + ".");
		originalLength = bodies[posIds[0]]->state->pos[axis] - bodies[negIds[0]]->state->pos[axis];
		if (!(originalLength > 0))
			throw ValueError("UniaxialStrainer: posIds[0] (#" + std::to_string(posIds[0]) + ") must lie further along the axis than negIds[0] (#" + std::to_string(negIds[0]) +
			                 "): their distance is " + num(originalLength) + ".");
		if (math::isnan(strainRate)) {
			if (!math::isfinite(absSpeed)) throw ValueError("UniaxialStrainer: strainRate or absSpeed must be given.");
			strainRate = absSpeed * (asymmetry == 0 ? 2 : 1) / originalLength;
		}
		accelTime = initAccelTime < 0 ? -initAccelTime * dt : initAccelTime;
		startTime = scene->time;
		unsigned block = 1u << axis;
		if (blockDisplacements) block |= State::DOF_XYZ;
		if (blockRotations) block |= State::DOF_RXRYRZ;
		for (const auto* v : { &posIds, &negIds })
			for (int id : *v)
				bodies[id]->state->blockedDOFs |= block;
		currentStrainRate = setSpeeds ? strainRate : Real(0);
		needsInit         = false;
	}
	const Real len = bodies.exists(posIds[0]) && bodies.exists(negIds[0]) ? bodies[posIds[0]]->state->pos[axis] - bodies[negIds[0]]->state->pos[axis] : originalLength;
	strain         = (len - originalLength) / originalLength;
	if (idleDone >= 0) {
		currentStrainRate = 0;
		if (idleDone++ >= idleIterations) {
			stopSimulation();
			active = false;
		}
	} else if (math::isfinite(stopStrain) && math::abs(strain) >= math::abs(stopStrain)) {
		currentStrainRate = 0;
		idleDone          = 0;
		if (idleIterations <= 0) {
			stopSimulation();
			active = false;
		}
	} else {
		if (limitStrain != 0 && notYetReversed && math::abs(strain) >= math::abs(limitStrain)) {
			strainRate *= -1;
			currentStrainRate *= -1;
			notYetReversed = false;
		}
		if (!setSpeeds) {
			const Real t      = scene->time - startTime;
			currentStrainRate = accelTime > 0 && t < accelTime ? strainRate * t / accelTime : strainRate;
		} else
			currentStrainRate = strainRate;
	}
	const Real v    = currentStrainRate * originalLength;  // the rate of elongation
	const Real vPos = asymmetry == 0 ? v / 2 : (asymmetry > 0 ? v : Real(0));
	const Real vNeg = asymmetry == 0 ? -v / 2 : (asymmetry < 0 ? -v : Real(0));
	for (const auto* ids : { &posIds, &negIds })
		for (int id : *ids) {
			if (!bodies.exists(id)) continue;
			State& s = *bodies[id]->state;
			if (blockDisplacements) s.vel = Vector3r::Zero();
			s.vel[axis] = ids == &posIds ? vPos : vNeg;
			if (blockRotations) s.angVel = Vector3r::Zero();
		}
	if (stressUpdateInterval <= 1 || scene->iter % stressUpdateInterval == 0) {
		scene->forces.sync();
		Real fPos = 0, fNeg = 0;
		for (int id : posIds)
			if (bodies.exists(id)) fPos += scene->forces.getForce(id)[axis];
		for (int id : negIds)
			if (bodies.exists(id)) fNeg += scene->forces.getForce(id)[axis];
		// the specimen pulls its ends towards each other in tension: positive stress
		avgStress = (fNeg - fPos) / (2 * crossSectionArea);
	}
}

// ---------------------------------------------------------------- TriaxialStateRecorder

void TriaxialStateRecorder::action() {
	TriaxialStressController* triax = nullptr;
	for (const auto& e : scene->engines)
		if ((triax = dynamic_cast<TriaxialStressController*>(e.get()))) break;
	if (!triax)
		throw std::runtime_error("TriaxialStateRecorder needs a TriaxialStressController (TriaxialCompressionEngine, ThreeDTriaxialEngine) in O.engines, and there is none.");
	const bool empty = openFile();
	if (empty) out << "iteration s11 s22 s33 e11 e22 e33 unb_force porosity kineticE\n";
	Vector3r s;
	for (int k = 0; k < 3; k++)
		s[k] = Real(0.5) * (triax->stress(2 * k)[k] + triax->stress(2 * k + 1)[k]);
	const Vector3r e   = triax->strainVec;
	const Real     unb = shop::unbalancedForce(*scene, false);
	porosity           = triax->porosity();
	out << scene->iter << " " << s[0] << " " << s[1] << " " << s[2] << " " << e[0] << " " << e[1] << " " << e[2] << " " << unb << " " << porosity << " "
	    << shop::kineticEnergy(*scene) << "\n";
	out.flush();
}

}  // namespace yade
