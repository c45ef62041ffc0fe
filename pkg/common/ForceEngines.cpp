#include "pkg/common/ForceEngines.hpp"
#include "pkg/common/Interpolation.hpp"
#include "pkg/common/Shapes.hpp"

namespace yade {

YADE_PLUGIN(ForceEngine)
YADE_PLUGIN(InterpolatingDirectedForceEngine)
YADE_PLUGIN(TorqueEngine)
YADE_PLUGIN(HarmonicForceEngine)
YADE_PLUGIN(RadialForceEngine)
YADE_PLUGIN(DragEngine)
YADE_PLUGIN(LinearDragEngine)
YADE_PLUGIN(AxialGravityEngine)
YADE_PLUGIN(CentralConstantAccelerationEngine)

namespace {
	const Sphere* sphereOf(const Body& b) { return b.shape ? dynamic_cast<const Sphere*>(b.shape.get()) : nullptr; }
	// the part of x - p perpendicular to the unit vector d
	Vector3r fromAxis(const Vector3r& x, const Vector3r& p, const Vector3r& d) {
		const Vector3r r = x - p;
		return r - r.dot(d) * d;
	}
}  // namespace

// f(forces, id) on every body of the engine's ids, checked
template <class F> void onIds(PartialEngine& e, F f) {
	e.checkIds();
	e.scene->forces.resize(e.scene->bodies->size());
	for (const int id : e.ids)
		f(e.scene->forces, id);
}

void ForceEngine::action() {
	onIds(*this, [&](ForceContainer& F, int id) { F.addForce(id, force); });
}

void InterpolatingDirectedForceEngine::action() {
	const Vector3r d = unitDirection(direction, *this, "direction");
	force            = interpolation::at(scene->time, times, magnitudes, wrap, *this, "magnitudes") * d;
	ForceEngine::action();
}

void TorqueEngine::action() {
	onIds(*this, [&](ForceContainer& F, int id) { F.addTorque(id, moment); });
}

void HarmonicForceEngine::action() {
	const Real t = scene->time;
	Vector3r   F;
	for (int k = 0; k < 3; k++)
		F[k] = A[k] * math::sin(2 * math::pi * f[k] * t + fi[k]);
	onIds(*this, [&](ForceContainer& forces, int id) { forces.addForce(id, F); });
}

void RadialForceEngine::action() {
	checkIds();
	const Vector3r d = unitDirection(axisDir, *this, "axisDir");
	scene->forces.resize(scene->bodies->size());
	for (const int id : ids) {
		const Vector3r r = fromAxis((*scene->bodies)[id]->state->pos, axisPt, d);
		const Real     n = r.norm();
		if (n > 0) scene->forces.addForce(id, fNorm * r / n);
	}
}

// f(forces, id, body, sphere) on the spheres among the engine's ids (the drag engines act on spheres only)
template <class F> void onSpheres(PartialEngine& e, F f) {
	onIds(e, [&](ForceContainer& forces, int id) {
		const Body& b = *(*e.scene->bodies)[id];
		if (const Sphere* s = sphereOf(b)) f(forces, id, b, *s);
	});
}

void DragEngine::action() {
	onSpheres(*this, [&](ForceContainer& F, int id, const Body& b, const Sphere& s) {
		const Vector3r& v  = b.state->vel;
		const Real      vn = v.norm();
		if (!(vn > 0)) return;
		const Real A = math::pi * s.radius * s.radius;
		// -v/|v| (rho |v|^2 Cd A / 2) = -v (rho |v| Cd A / 2)
		F.addForce(id, -v * (Real(0.5) * Rho * vn * Cd * A));
	});
}

void LinearDragEngine::action() {
	onSpheres(*this, [&](ForceContainer& F, int id, const Body& b, const Sphere& s) { F.addForce(id, -(6 * math::pi * nu * s.radius) * b.state->vel); });
}

void AxialGravityEngine::action() {
	const Vector3r d = unitDirection(axisDirection, *this, "axisDirection");
	scene->forces.resize(scene->bodies->size());
	for (const auto& b : *scene->bodies) {
		if (!b || b->isClumpMember() || (mask != 0 && !b->maskCompatible(mask))) continue;
		const Vector3r r = fromAxis(b->state->pos, axisPoint, d);
		const Real     n = r.norm();
		if (n > 0) scene->forces.addForce(b->id, -(acceleration * b->state->mass / n) * r);
	}
}

void CentralConstantAccelerationEngine::action() {
	const auto& bodies = scene->bodies->body;
	if (centralBody < 0 || size_t(centralBody) >= bodies.size() || !bodies[centralBody])
		throw IndexError("CentralConstantAccelerationEngine.centralBody is " + std::to_string(centralBody) + ", which is no body of the scene.");
	const Vector3r c   = bodies[centralBody]->state->pos;
	Vector3r       sum = Vector3r::Zero();
	scene->forces.resize(bodies.size());
	for (const auto& b : bodies) {
		if (!b || b->id == centralBody || b->isClumpMember() || (mask != 0 && !b->maskCompatible(mask))) continue;
		const Vector3r r = c - b->state->pos;
		const Real     n = r.norm();
		if (!(n > 0)) continue;
		const Vector3r F = (accel * b->state->mass / n) * r;
		scene->forces.addForce(b->id, F);
		sum += F;
	}
	if (reciprocal) scene->forces.addForce(centralBody, -sum);
}

}  // namespace yade
