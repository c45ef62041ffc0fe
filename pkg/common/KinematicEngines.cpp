#include "pkg/common/KinematicEngines.hpp"
#include "pkg/common/Interpolation.hpp"

#include <cmath>

namespace yade {

YADE_PLUGIN(KinematicEngine)
YADE_PLUGIN(CombinedKinematicEngine)
YADE_PLUGIN(TranslationEngine)
YADE_PLUGIN(RotationEngine)
YADE_PLUGIN(HelixEngine)
YADE_PLUGIN(InterpolatingHelixEngine)
YADE_PLUGIN(HarmonicMotionEngine)
YADE_PLUGIN(HarmonicRotationEngine)
YADE_PLUGIN(ServoPIDController)
YADE_PLUGIN(StepDisplacer)

namespace {
	Real positiveDt(const Scene& s, const Serializable& who) {
		if (!(s.dt > 0)) throw ValueError(who.getClassName() + ": the time step O.dt must be positive.");
		return s.dt;
	}
}  // namespace

void KinematicEngine::resetVelocities(Scene& scene, const std::vector<int>& ids) {
	for (const int id : ids) {
		State& s = *(*scene.bodies)[id]->state;
		s.vel = s.angVel = Vector3r::Zero();
	}
}

void KinematicEngine::keepArrays(Scene& scene, const std::vector<int>& ids) {
	SphereKinematics& K = scene.kinematics;
	if (!K.current(scene.bodies->size())) return;  // (stale: the next contact loop reads every body anyway)
	for (const int id : ids) {
		if (K.pr[id].rad < 0) continue;  // (not a sphere of the arrays)
		const State& s = *(*scene.bodies)[id]->state;
		K.va[id]       = { s.vel, s.angVel };
	}
}

void KinematicEngine::action() {
	checkIds();
	resetVelocities(*scene, ids);
	apply(ids);
	keepArrays(*scene, ids);
}

void CombinedKinematicEngine::action() {
	// (the ids of the first engine when none were given: the combination operates on those)
	if (ids.empty() && !comb.empty() && comb[0]) ids = comb[0]->ids;
	checkIds();
	KinematicEngine::resetVelocities(*scene, ids);
	for (const auto& e : comb) {
		if (!e || e->dead) continue;
		e->scene = scene;
		e->apply(ids);
	}
	KinematicEngine::keepArrays(*scene, ids);
}

void TranslationEngine::postLoad(const std::string& attr) {
	if (attr == "translationAxis") translationAxis = unitDirection(translationAxis, *this, "translationAxis");
}

void TranslationEngine::apply(const std::vector<int>& ids) {
	const Vector3r v = velocity * unitDirection(translationAxis, *this, "translationAxis");
	for (const int id : ids)
		(*scene->bodies)[id]->state->vel += v;
}

void RotationEngine::postLoad(const std::string& attr) {
	if (attr == "rotationAxis") rotationAxis = unitDirection(rotationAxis, *this, "rotationAxis");
}

void RotationEngine::apply(const std::vector<int>& ids) {
	const Vector3r axis = unitDirection(rotationAxis, *this, "rotationAxis");
	const Vector3r w    = axis * angularVelocity;
	if (!rotateAroundZero) {
		for (const int id : ids)
			(*scene->bodies)[id]->state->angVel += w;
		return;
	}
	// about the axis through zeroPoint: the velocity is the chord of the step's arc over dt, so that the position after
	// NewtonIntegrator's step is the position turned by angularVelocity*dt about that axis (not a tangent's drift away)
	const Real        dt = positiveDt(*scene, *this);
	const Quaternionr q(AngleAxisr(angularVelocity * dt, axis));
	for (const int id : ids) {
		State&         s      = *(*scene->bodies)[id]->state;
		const Vector3r newPos = q * (s.pos - zeroPoint) + zeroPoint;
		s.angVel += w;
		s.vel += (newPos - s.pos) / dt;
	}
}

void HelixEngine::apply(const std::vector<int>& ids) {
	// a helix turns about a line: the axis through zeroPoint (doc/decisions.md)
	rotateAroundZero    = true;
	const Vector3r axis = unitDirection(rotationAxis, *this, "rotationAxis");
	angleTurned += angularVelocity * positiveDt(*scene, *this);
	for (const int id : ids)
		(*scene->bodies)[id]->state->vel += linearVelocity * axis;
	RotationEngine::apply(ids);
}

void InterpolatingHelixEngine::apply(const std::vector<int>& ids) {
	angularVelocity = interpolation::at(scene->time, times, angularVelocities, wrap, *this, "angularVelocities");
	linearVelocity  = angularVelocity * slope;
	HelixEngine::apply(ids);
}

void HarmonicMotionEngine::apply(const std::vector<int>& ids) {
	// the increment over this step of the displacement A cos(w t + fi), per component (doc/decisions.md)
	const Real     dt = positiveDt(*scene, *this), t = scene->time;
	const Vector3r w  = f * (2 * math::pi);
	Vector3r       v;
	for (int k = 0; k < 3; k++)
		v[k] = A[k] * (math::cos(w[k] * (t + dt) + fi[k]) - math::cos(w[k] * t + fi[k])) / dt;
	for (const int id : ids)
		(*scene->bodies)[id]->state->vel += v;
}

void HarmonicRotationEngine::apply(const std::vector<int>& ids) {
	const Real dt = positiveDt(*scene, *this), t = scene->time, w = f * 2 * math::pi;
	angularVelocity = A * (math::cos(w * (t + dt) + fi) - math::cos(w * t + fi)) / dt;
	RotationEngine::apply(ids);
}

void ServoPIDController::apply(const std::vector<int>& ids) {
	const Vector3r a = unitDirection(axis, *this, "axis");
	if (iterPrevStart < 0 || Real(scene->iter) - iterPrevStart >= iterPeriod) {
		scene->forces.sync();
		Vector3r F = Vector3r::Zero();
		for (const int id : ids)
			F += scene->forces.totalForce(id);
		const Real along = F.dot(a);
		current          = along * a;
		// the force against the motion along the axis is what is controlled: pushing on a sample along +axis, the
		// sample pushes back along -axis (doc/decisions.md)
		errorCur = target - (-along);
		iTerm += errorCur;
		curVel = kP * errorCur + kI * iTerm + kD * (errorCur - errorPrev);
		if (maxVelocity > 0 && math::abs(curVel) > maxVelocity) curVel = math::sign(curVel) * maxVelocity;
		errorPrev     = errorCur;
		iterPrevStart = Real(scene->iter);
	}
	translationAxis = a;
	velocity        = curVel;
	TranslationEngine::apply(ids);
}

void StepDisplacer::action() {
	checkIds();
	const Real n = rot.norm();
	if (!(n > 0) || !math::isfinite(n)) throw ValueError("StepDisplacer.rot must be a non-zero, finite quaternion (a rotation).");
	const Quaternionr q = Quaternionr(rot.coeffs() / n);
	if (setVelocities) {
		const Real       dt = positiveDt(*scene, *this);
		const AngleAxisr aa(q);
		const Vector3r   w = aa.axis() * aa.angle() / dt;
		for (const int id : ids) {
			State& s = *(*scene->bodies)[id]->state;
			s.vel    = mov / dt;
			s.angVel = w;
		}
		KinematicEngine::keepArrays(*scene, ids);
		return;
	}
	for (const int id : ids) {
		State& s = *(*scene->bodies)[id]->state;
		s.pos += mov;
		s.ori = q * s.ori;
		s.ori.normalize();
	}
}

}  // namespace yade
