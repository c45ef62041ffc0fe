#include "pkg/dem/Integrator.hpp"

#include <algorithm>
#include <cmath>

namespace yade {

YADE_PLUGIN(Integrator)
YADE_PLUGIN(RungeKuttaCashKarp54Integrator)
YADE_PLUGIN(GeneralIntegratorInsertionSortCollider)

void Integrator::collectBodies() {
	moved.clear();
	for (const auto& b : *scene->bodies)
		if (b && b->state && !b->isClumpMember()) moved.push_back(b->id);
}

void Integrator::getState(std::vector<Real>& x) const {
	x.resize(moved.size() * perBody);
	for (size_t k = 0; k < moved.size(); k++) {
		const State& s = *(*scene->bodies)[moved[k]]->state;
		Real*        p = &x[k * perBody];
		for (int i = 0; i < 3; i++)
			p[i] = s.pos[i], p[3 + i] = s.vel[i], p[10 + i] = s.angVel[i];
		p[6] = s.ori.w(), p[7] = s.ori.x(), p[8] = s.ori.y(), p[9] = s.ori.z();
	}
}

void Integrator::setState(const std::vector<Real>& x) {
	for (size_t k = 0; k < moved.size(); k++) {
		State&      s = *(*scene->bodies)[moved[k]]->state;
		const Real* p = &x[k * perBody];
		s.pos         = Vector3r(p[0], p[1], p[2]);
		s.vel         = Vector3r(p[3], p[4], p[5]);
		s.ori         = Quaternionr(p[6], p[7], p[8], p[9]);
		s.ori.normalize();
		s.angVel = Vector3r(p[10], p[11], p[12]);
	}
	SphereKinematics::bump();  // (the bodies moved: the contact loop's arrays are stale)
}

void Integrator::derivatives(Real t, const std::vector<Real>& x, std::vector<Real>& dxdt) {
	Scene&       sc = *scene;
	const size_t nb = sc.bodies->size();
	setState(x);
	sc.time = t;
	sc.forces.resize(nb);
	sc.forces.reset();
	size_t at = 0;
	for (size_t g = 0; g < slaveGroups.size(); g++)
		for (int j = 0; j < slaveGroups[g] && at < slaveEngines.size(); j++, at++) {
			const auto& e = slaveEngines[at];
			if (!e) continue;
			e->scene = scene;
			if (e->dead || !e->isActivated()) continue;
			SphereKinematics::bump();
			e->action();
		}
	if (sc.bodies->size() != nb) throw std::runtime_error(getClassName() + ": the slaves added or removed bodies while the state was integrated.");
	sc.forces.sync();
	dxdt.resize(x.size());
	for (size_t k = 0; k < moved.size(); k++) {
		const Body&  b = *(*sc.bodies)[moved[k]];
		const State& s = *b.state;
		const Real*  p = &x[k * perBody];
		Real*        d = &dxdt[k * perBody];
		const Vector3r v(p[3], p[4], p[5]), w(p[10], p[11], p[12]);
		const Quaternionr q(p[6], p[7], p[8], p[9]);
		const Vector3r    F = sc.forces.totalForce(b.id), M = sc.forces.totalTorque(b.id);
		// translation: x' = v, v' = F/m (none along blocked DOFs)
		for (int i = 0; i < 3; i++) {
			d[i]     = v[i];
			d[3 + i] = (s.mass > 0 && !s.isBlocked(i)) ? F[i] / s.mass : Real(0);
		}
		// orientation: q' = (0, w) q / 2 (w in global axes)
		const Vector3r qv(q.x(), q.y(), q.z());
		const Real     dw  = -w.dot(qv) / 2;
		const Vector3r dqv = (q.w() * w + w.cross(qv)) / 2;
		d[6] = dw, d[7] = dqv[0], d[8] = dqv[1], d[9] = dqv[2];
		// rotation: w' = I⁻¹ (M - w x I w) with I in global axes (a sphere: M/I)
		Vector3r a = Vector3r::Zero();
		if (s.inertia.minCoeff() > 0) {
			if (b.isAspherical()) {
				const Matrix3r R  = s.ori.toRotationMatrix();
				const Matrix3r I  = R * s.inertia.asDiagonal() * R.transpose();
				const Matrix3r Ii = R * s.inertia.cwiseInverse().asDiagonal() * R.transpose();
				a                 = Ii * (M - w.cross(I * w));
			} else
				a = M.cwiseQuotient(s.inertia);
		}
		for (int i = 0; i < 3; i++)
			d[10 + i] = s.isBlocked(3 + i) ? Real(0) : a[i];
	}
}

void RungeKuttaCashKarp54Integrator::action() {
	for (const char* a : { "abs_err", "rel_err" }) {
		const Real v = std::string(a) == "abs_err" ? abs_err : rel_err;
		if (!(v >= 0) || !math::isfinite(v)) throw ValueError(std::string("RungeKuttaCashKarp54Integrator.") + a + " must be a non-negative number.");
	}
	if (!(abs_err > 0 || rel_err > 0)) throw ValueError("RungeKuttaCashKarp54Integrator: abs_err and rel_err are both zero: no tolerance can be met.");
	if (!(a_x >= 0) || !(a_dxdt >= 0)) throw ValueError("RungeKuttaCashKarp54Integrator: a_x and a_dxdt must be non-negative.");
	Scene&     sc = *scene;
	const Real t0 = sc.time, dt = sc.dt, tEnd = t0 + dt;
	if (!(dt > 0)) throw ValueError("RungeKuttaCashKarp54Integrator: O.dt must be positive.");
	collectBodies();
	// Cash-Karp's tableau: the nodes, the stages' weights, the fifth-order weights and the differences to the fourth
	static const Real c[6]    = { 0, Real(1) / 5, Real(3) / 10, Real(3) / 5, 1, Real(7) / 8 };
	static const Real A[6][5] = { { 0 },
		                      { Real(1) / 5 },
		                      { Real(3) / 40, Real(9) / 40 },
		                      { Real(3) / 10, Real(-9) / 10, Real(6) / 5 },
		                      { Real(-11) / 54, Real(5) / 2, Real(-70) / 27, Real(35) / 27 },
		                      { Real(1631) / 55296, Real(175) / 512, Real(575) / 13824, Real(44275) / 110592, Real(253) / 4096 } };
	static const Real b5[6]   = { Real(37) / 378, 0, Real(250) / 621, Real(125) / 594, 0, Real(512) / 1771 };
	static const Real b4[6]   = { Real(2825) / 27648, 0, Real(18575) / 48384, Real(13525) / 55296, Real(277) / 14336, Real(1) / 4 };
	std::vector<Real> x, x5, xs, err, k[6];
	getState(x);
	const size_t n = x.size();
	Real         t = t0, h = nextStep > 0 ? nextStep : stepsize;
	if (!(h > 0)) h = dt;
	try {
		while (tEnd - t > dt * Real(1e-12)) {
			h = std::min(h, tEnd - t);
			for (int s = 0; s < 6; s++) {
				xs = x;
				for (int j = 0; j < s; j++)
					if (A[s][j] != 0)
						for (size_t i = 0; i < n; i++)
							xs[i] += h * A[s][j] * k[j][i];
				derivatives(t + c[s] * h, xs, k[s]);
			}
			x5 = x;
			Real e = 0;
			for (size_t i = 0; i < n; i++) {
				Real sum = 0, diff = 0;
				for (int s = 0; s < 6; s++)
					sum += b5[s] * k[s][i], diff += (b5[s] - b4[s]) * k[s][i];
				x5[i] += h * sum;
				const Real scale = abs_err + rel_err * (a_x * math::abs(x[i]) + a_dxdt * h * math::abs(k[0][i]));
				const Real ei    = math::abs(h * diff) / scale;
				if (!(ei <= e)) e = math::isfinite(ei) ? std::max(e, ei) : std::numeric_limits<Real>::infinity();
			}
			if (e <= 1) {
				x = x5;
				for (size_t b = 0; b < moved.size(); b++) {  // (the orientation stays a unit quaternion)
					Real* q = &x[b * perBody + 6];
					Real  m = math::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
					if (m > 0)
						for (int j = 0; j < 4; j++)
							q[j] /= m;
				}
				t += h;
				integrationsteps++;
				h *= e > 0 ? std::min(Real(5), Real(0.9) * math::pow(e, Real(-0.2))) : Real(5);
			} else {
				if (!math::isfinite(e)) h /= 10;
				else h *= std::max(Real(0.1), Real(0.9) * math::pow(e, Real(-0.25)));
				if (!(h > dt * Real(1e-14)))
					throw std::runtime_error("RungeKuttaCashKarp54Integrator: the substep became too small (" + std::to_string(double(h)) +
					                         " s) to meet abs_err and rel_err: the state is not smooth (or not finite) there.");
			}
		}
	} catch (...) {
		setState(x);  // (the last accepted state, not a stage's)
		sc.time = t0;
		throw;
	}
	nextStep = h;
	setState(x);
	sc.time = t0;  // (the scene adds dt after the engines)
	Real mv2 = 0;
	for (const Body::id_t id : moved)
		mv2 = std::max(mv2, (*sc.bodies)[id]->state->vel.squaredNorm());
	maxVelocitySq = mv2;
}

}  // namespace yade
