#include "pkg/dem/NewtonIntegrator.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <limits>
#include <omp.h>

namespace yade {

YADE_PLUGIN(NewtonIntegrator)

namespace {
	// Cundall's damping (2.9) on one component a of an acceleration (velocity v, hdt = Δt/2): a (1 - λ sgn(a (v + a Δt/2))),
	// the factor 1 - λ (dm), 1 + λ (dp) or exactly 1 (selects, not branches: the sign is random from body to body, and
	// mispredicted branches cost more than the rest)
	inline Real cundallDamped(Real a, Real v, Real hdt, Real dm, Real dp) {
		const Real x = a * (v + hdt * a);
		Real       c = x > 0 ? dm : Real(1);
		c            = x < 0 ? dp : c;
		return a * c;
	}
	inline void cundallDamp(Real dt, Real damping, const Vector3r& vel, Vector3r& accel) {
		const Real hdt = Real(0.5) * dt, dm = 1 - damping, dp = 1 + damping;
		for (int i = 0; i < 3; i++)
			accel[i] = cundallDamped(accel[i], vel[i], hdt, dm, dp);
	}
	// bodies and their states a few ids ahead of i (below end) are fetched while body i is integrated
	YADE_ALWAYS_INLINE void prefetchBodies(const std::shared_ptr<Body>* bodies, long i, long end) {
		if (i + 8 < end && bodies[i + 8]) __builtin_prefetch(bodies[i + 8].get());
		if (i + 4 < end && bodies[i + 4]) {
			const char* s = reinterpret_cast<const char*>(bodies[i + 4]->state.get());
			__builtin_prefetch(s, 1), __builtin_prefetch(s + 64, 1), __builtin_prefetch(s + 128, 1), __builtin_prefetch(s + 192, 1);
		}
	}
	// A body moved by NewtonIntegrator, in the scene's arrays (unless it is not a sphere there): its motion as the
	// loop's gather would measure it into maxDisp, or `bad` for a non-finite one (the arrays are then left stale).
	YADE_ALWAYS_INLINE void keepKinematics(SphereKinematics::PosRad& pr, SphereKinematics::VelAng& va, const Vector3r& pos, const Vector3r& vel,
	                                       const Vector3r& angVel, double& maxDisp, bool& bad) {
		if (pr.rad < 0) return;
		const double d = double((pos - pr.pos).norm());
		if (!std::isfinite(d)) {
			bad = true;
			return;
		}
		maxDisp = std::max(maxDisp, d);
		pr.pos  = pos;
		va      = { vel, angVel };
	}
	inline Vector3r blockedZero(Vector3r v, unsigned blocked, int shift) {
		if (!blocked) return v;
		for (int i = 0; i < 3; i++)
			if (blocked & (1u << (i + shift))) v[i] = 0;
		return v;
	}
	// ori := rotation by |w| dt about w, then ori (the quaternion of AngleAxis(|w| dt, w/|w|): cos x and sin(x) w/|w| with
	// the half-angle x = |w| dt/2). For the small half-angles of DEM steps cos x and sin(x)/|w| = dt/2 (sin x)/x come
	// from their Taylor series in x² = |w|² dt²/4, exact to rounding there (the first omitted terms are below 1e-21
	// relative for x < 0.01), with neither square root nor division: the Horner form with the coefficients 1/n! as
	// constants multiplies where the terms x²/6, x²/20, ... would divide in a chain (which cost more than the rest of
	// the body's step). The normalisation multiplies by the reciprocal norm (within an ulp of dividing).
	inline void rotateByAngVel(Quaternionr& ori, const Vector3r& w, Real dt) {
		const Real w2 = w.squaredNorm();
		if (w2 == 0) return;
		const Real h = Real(0.5) * dt, x2 = w2 * h * h;
		Real       c, k;  // cos x, sin(x)/|w|
		// (x^8/9! must stay below the precision: 0.01 for double and long double, 2e-4 for float128)
		constexpr double cutoff = std::numeric_limits<Real>::epsilon() >= 1e-20 ? 0.01 : 2e-4;
		if (x2 < Real(cutoff * cutoff)) {
			const Real s3 = Real(1) / 6, s5 = Real(1) / 120, s7 = Real(1) / 5040;
			const Real c2 = Real(1) / 2, c4 = Real(1) / 24, c6 = Real(1) / 720, c8 = Real(1) / 40320;
			k = h * (1 - x2 * (s3 - x2 * (s5 - x2 * s7)));
			c = 1 - x2 * (c2 - x2 * (c4 - x2 * (c6 - x2 * c8)));
		} else {
			const Real wn = std::sqrt(w2), x = h * wn;
			k = std::sin(x) / wn, c = std::cos(x);
		}
		const Vector3r v = k * w;
		ori              = Quaternionr(c, v[0], v[1], v[2]) * ori;
		const Real n = ori.norm();
		if (n > 0) ori.coeffs() *= 1 / n;  // (as normalize(): a zero quaternion stays zero)
	}
	// What one step of the common case needs: a free body (no blocked DOFs) with positive mass and inertia, damped,
	// rotating as a sphere, without permanent forces or a group mask.
	struct PlainStep {
		Real     dt, dm, dp;  // dm, dp: Cundall's factor 1 - λ sgn(x) for x > 0 and x < 0
		Vector3r gravity;
		bool     dampGravity, exactAsphericalRot;
		bool     energy, kinSplit, damped;  // (damped: damping != 0)
		SphereKinematics::PosRad* pr;  // the scene's arrays to write (null: they are stale)
		SphereKinematics::VelAng* va;
	};
	// the energies of a step's bodies, summed in the order of the bodies
	struct StepEnergies {
		Real kin = 0, kinT = 0, kinR = 0, damp = 0, grav = 0;
	};
	// (the general code and the common case add the same terms with these)
	// a body's kinetic energies at the start of the step, with the mid-step velocities of the previous step
	YADE_ALWAYS_INLINE void addKinetic(const State& s, bool aspherical, bool kinSplit, StepEnergies& E) {
		const Real et = Real(0.5) * s.mass * s.vel.squaredNorm();
		Real       er;
		if (aspherical) {
			const Vector3r wl = s.ori.conjugate() * s.angVel;
			er                = Real(0.5) * wl.dot(s.inertia.cwiseProduct(wl));
		} else
			er = Real(0.5) * s.angVel.dot(s.inertia.cwiseProduct(s.angVel));
		if (kinSplit) E.kinT += et, E.kinR += er;
		else E.kin += et + er;
	}
	// what Cundall's damping took from an acceleration in this step (cut: undamped - damped; m: the mass or the
	// inertia, per component; v: the velocity before the step)
	YADE_ALWAYS_INLINE Real dampingWork(const Vector3r& cut, const Vector3r& m, const Vector3r& v, Real dt) {
		return (cut.cwiseProduct(m)).cwiseProduct(v).cwiseAbs().sum() * dt;
	}
	struct alignas(64) Cursor {
		std::atomic<long> next { 0 };
	};
	struct PlainResult {
		Real   maxV2   = 0;
		double maxDisp = 0;
		bool   badDisp = false;
	};
	// Bodies begin..end-1: those of the common case here, with the same operations as NewtonIntegrator's general code
	// in the same order (bit-identical results, energies included) but without its tests, and with every parameter in a
	// local (the general code, a lambda capturing by reference, reloads them after each store into a State); the
	// others by general(i), which adds its energies to E (so that all are summed in the order of the bodies).
	using General = std::function<void(long)>;
	template <bool energy>
	YADE_ALWAYS_INLINE PlainResult integratePlainBody(const PlainStep P, const std::shared_ptr<Body>* bodies, long begin, long end, const Vector3r* F,
	                                                  const Vector3r* T, const General& general, StepEnergies& E) {
		const Real     dt = P.dt, hdt = Real(0.5) * P.dt, dm = P.dm, dp = P.dp;
		const Vector3r g     = P.gravity;
		const bool     dampG = P.dampGravity, exact = P.exactAsphericalRot, kinSplit = P.kinSplit, damping = P.damped;
		const bool     gravity = g != Vector3r::Zero();
		SphereKinematics::PosRad* const pr = P.pr;
		SphereKinematics::VelAng* const va = P.va;
		Real                            maxV2   = 0;
		double                          maxDisp = 0;
		bool                            bad     = false;
		StepEnergies                    e       = E;
		auto damped = [hdt, dm, dp](Real a, Real v) { return cundallDamped(a, v, hdt, dm, dp); };
		for (long i = begin; i < end; i++) {
			prefetchBodies(bodies, i, end);
			const Body* b = bodies[i].get();
			if (!b) continue;
			State& s = *b->state;
			if (!(s.blockedDOFs == 0 && s.isDamped && s.mass > 0 && s.inertia[0] > 0 && s.inertia[1] > 0 && s.inertia[2] > 0 && b->id == i &&
			      !b->isClumpMember() && !(exact && b->isAspherical()))) {
				if (energy) E = e;
				general(i);
				if (energy) e = E;
				continue;
			}
			if (energy) {
				addKinetic(s, b->isAspherical(), kinSplit, e);
				if (gravity) e.grav += -g.dot(s.vel) * s.mass * dt;
			}
			Vector3r la = F[i] / s.mass;
			if (dampG) la += g;
			const Vector3r undampedL = la;
			la = Vector3r(damped(la[0], s.vel[0]), damped(la[1], s.vel[1]), damped(la[2], s.vel[2]));
			if (energy && damping) e.damp += dampingWork(undampedL - la, Vector3r::Constant(s.mass), s.vel, dt);
			if (!dampG) la += g;
			Vector3r vel = s.vel + dt * la;
			Vector3r aa  = T[i].cwiseQuotient(s.inertia);
			const Vector3r undampedA = aa;
			aa           = Vector3r(damped(aa[0], s.angVel[0]), damped(aa[1], s.angVel[1]), damped(aa[2], s.angVel[2]));
			if (energy && damping) e.damp += dampingWork(undampedA - aa, s.inertia, s.angVel, dt);
			const Vector3r angVel = s.angVel + dt * aa;
			const Vector3r pos    = s.pos + vel * dt;
			s.vel = vel, s.angVel = angVel, s.pos = pos;
			rotateByAngVel(s.ori, angVel, dt);
			maxV2 = std::max(maxV2, vel.squaredNorm());
			if (pr) keepKinematics(pr[i], va[i], pos, vel, angVel, maxDisp, bad);
		}
		if (energy) E = e;
		return { maxV2, maxDisp, bad };
	}
	PlainResult integratePlain(const PlainStep P, const std::shared_ptr<Body>* bodies, long begin, long end, const Vector3r* F, const Vector3r* T,
	                           const General& general, StepEnergies& E) {
		return P.energy ? integratePlainBody<true>(P, bodies, begin, end, F, T, general, E)
		                : integratePlainBody<false>(P, bodies, begin, end, F, T, general, E);
	}
#if defined(YADE_AVX2_CLONES)
	// the same compiled for AVX2 (lib/base/Math.hpp)
	YADE_TARGET_AVX2 PlainResult integratePlainAvx2(const PlainStep P, const std::shared_ptr<Body>* bodies, long begin, long end,
	                                                               const Vector3r* F, const Vector3r* T, const General& general, StepEnergies& E) {
		return P.energy ? integratePlainBody<true>(P, bodies, begin, end, F, T, general, E)
		                : integratePlainBody<false>(P, bodies, begin, end, F, T, general, E);
	}
#endif
	PlainResult integratePlainBest(const PlainStep P, const std::shared_ptr<Body>* bodies, long begin, long end, const Vector3r* F, const Vector3r* T,
	                               const General& general, StepEnergies& E) {
#if defined(YADE_AVX2_CLONES)
		if (useAvx2()) return integratePlainAvx2(P, bodies, begin, end, F, T, general, E);
#endif
		return integratePlain(P, bodies, begin, end, F, T, general, E);
	}
	// one Fincham/Allen step for aspherical rotation (§2.1.5); updates angMom, angVel and ori
	void asphericalRotate(State& s, const Vector3r& M, Real dt) {
		Matrix3r A = s.ori.conjugate().toRotationMatrix();  // global -> local
		Vector3r lHalf = s.angMom + Real(0.5) * dt * M;      // L° (on-step estimate)
		s.angMom += dt * M;                                   // L⊕
		Vector3r lLoc  = A * lHalf, lLocNext = A * s.angMom;
		Vector3r wLoc  = lLoc.cwiseQuotient(s.inertia);
		Vector3r wNext = lLocNext.cwiseQuotient(s.inertia);
		auto     dq    = [](const Quaternionr& q, const Vector3r& w) {
                        // q̇ = ½ Q(q)·(0, w)
                        Quaternionr d;
                        d.w() = Real(0.5) * (-q.x() * w[0] - q.y() * w[1] - q.z() * w[2]);
                        d.x() = Real(0.5) * (q.w() * w[0] - q.z() * w[1] + q.y() * w[2]);
                        d.y() = Real(0.5) * (q.z() * w[0] + q.w() * w[1] - q.x() * w[2]);
                        d.z() = Real(0.5) * (-q.y() * w[0] + q.x() * w[1] + q.w() * w[2]);
                        return d;
		};
		Quaternionr q0 = s.ori, d0 = dq(q0, wLoc);
		Quaternionr qHalf(q0.w() + d0.w() * dt / 2, q0.x() + d0.x() * dt / 2, q0.y() + d0.y() * dt / 2, q0.z() + d0.z() * dt / 2);
		Quaternionr d1 = dq(qHalf, wNext);
		s.ori          = Quaternionr(q0.w() + d1.w() * dt, q0.x() + d1.x() * dt, q0.y() + d1.y() * dt, q0.z() + d1.z() * dt);
		s.ori.normalize();
		s.angVel = s.ori.toRotationMatrix() * wNext;
	}
}

void NewtonIntegrator::action() {
	Scene&     sc      = *scene;
	const Real dt      = sc.dt;
	const bool energy  = sc.trackEnergy;
	auto&      bodies  = sc.bodies->body;
	const long nb      = long(bodies.size());
	sc.forces.resize(bodies.size());
	sc.forces.sync();
	const bool usePerm = sc.forces.permForceUsed();
	Real         maxV2 = 0;
	StepEnergies En;
	// The scene's SphereKinematics, when they are current (the InteractionLoop gathered them in this step and nothing
	// changed a body since), are kept so as the bodies move: the next step's loop then need not read the objects.
	SphereKinematics& K       = sc.kinematics;
	const bool        writeK  = K.current(size_t(nb));
	double            maxDisp = 0;      // the largest displacement of a sphere in the arrays
	bool              badDisp = false;  // a non-finite one: the arrays are left stale (the loop then starts again)

	auto integrate = [&](long i, Real& mv2, StepEnergies& E, double& md, bool& bad) {
		const auto& bp = bodies[i];
		if (!bp || bp->isClumpMember()) return;  // (clump members, when clumps come, must keep the SphereKinematics too)
		Body&    b = *bp;
		State&   s = *b.state;
		Vector3r f = sc.forces.getForce(b.id), m = sc.forces.getTorque(b.id);
		if (usePerm) f += sc.forces.getPermForce(b.id), m += sc.forces.getPermTorque(b.id);
		if (energy) {
			addKinetic(s, b.isAspherical(), kinSplit, E);
			if (gravity != Vector3r::Zero() && s.blockedDOFs != State::DOF_ALL) E.grav += -gravity.dot(s.vel) * s.mass * dt;
		}
		if (s.blockedDOFs != State::DOF_ALL && s.mass > 0) {
			// translation
			Vector3r linAccel = f / s.mass;
			if (dampGravity) linAccel += gravity;
			if (damping != 0 && s.isDamped) {
				Vector3r undamped = linAccel;
				cundallDamp(dt, damping, s.vel, linAccel);
				if (energy) E.damp += dampingWork(undamped - linAccel, Vector3r::Constant(s.mass), s.vel, dt);
			}
			if (!dampGravity) linAccel += gravity;
			s.vel += dt * blockedZero(linAccel, s.blockedDOFs, 0);
			// rotation
			if (!b.isAspherical() || !exactAsphericalRot) {
				Vector3r angAccel = m.cwiseQuotient(s.inertia);
				if (!(s.inertia[0] > 0 && s.inertia[1] > 0 && s.inertia[2] > 0))
					for (int k = 0; k < 3; k++)
						if (!(s.inertia[k] > 0)) angAccel[k] = 0;
				if (damping != 0 && s.isDamped) {
					Vector3r undamped = angAccel;
					cundallDamp(dt, damping, s.angVel, angAccel);
					if (energy) E.damp += dampingWork(undamped - angAccel, s.inertia, s.angVel, dt);
				}
				s.angVel += dt * blockedZero(angAccel, s.blockedDOFs, 3);
			}
		}
		const bool move = mask <= 0 || (b.groupMask & mask);
		if (move) {
			// positions and orientations
			s.pos += s.vel * dt;
			if (b.isAspherical() && exactAsphericalRot && s.blockedDOFs != State::DOF_ALL && s.inertia.minCoeff() > 0) {
				Vector3r M = m;
				if (damping != 0 && s.isDamped)  // first-order form: the angular acceleration is not known in global axes
					for (int k = 0; k < 3; k++)
						M[k] *= 1 - damping * math::sign(M[k] * s.angVel[k]);
				asphericalRotate(s, blockedZero(M, s.blockedDOFs, 3), dt);
			} else
				rotateByAngVel(s.ori, s.angVel, dt);
			mv2 = std::max(mv2, s.vel.squaredNorm());
		}
		if (writeK) keepKinematics(K.pr[i], K.va[i], s.pos, s.vel, s.angVel, md, bad);
	};

	// the common case (see integratePlain): all bodies of a step without permanent forces or a group mask
	const bool      plain = !usePerm && mask <= 0;
	const PlainStep P { dt,     1 - damping, 1 + damping,  gravity,     dampGravity, exactAsphericalRot, energy, kinSplit, damping != 0,
                            writeK ? K.pr.data() : nullptr, writeK ? K.va.data() : nullptr };
	const Vector3r* F = sc.forces.forceData(0);
	const Vector3r* T = sc.forces.torqueData(0);
	const int nThreads = ompThreads > 0 ? ompThreads : omp_get_max_threads();
	if (nThreads > 1 && nb > 2000) {
		constexpr long            chunk = 256;
		std::unique_ptr<Cursor[]> cursors(new Cursor[nThreads]);  // (per part: the next chunk's offset in it)
#pragma omp parallel num_threads(nThreads)
		{
			Real         mv2 = 0;
			StepEnergies E;
			double       md  = 0;
			bool         bad = false;
			if (plain) {
				// Each thread moves its own contiguous part of the bodies (as ForceContainer::sync and reset split them on the same number of threads:
				// their State objects and array entries stay with its core from step to step), in chunks, then takes the
				// chunks left in the other parts (the cores of a virtual machine can run at different speeds; no body's
				// motion depends on which thread moves it). Faster than chunks all taken in turn (in-process
				// alternation, +4-7 %), which was faster than a static split.
				const General general = [&](long i) { integrate(i, mv2, E, md, bad); };
				const int     t = omp_get_thread_num(), k = omp_get_num_threads();
				for (int d = 0; d < k; d++) {
					const int  l  = (t + d) % k;
					const long lo = nb * l / k, hi = nb * (l + 1) / k;
					for (long c; (c = lo + cursors[l].next.fetch_add(chunk, std::memory_order_relaxed)) < hi;) {
						PlainResult r = integratePlainBest(P, bodies.data(), c, std::min(hi, c + chunk), F, T, general, E);
						mv2 = std::max(mv2, r.maxV2), md = std::max(md, r.maxDisp), bad = bad || r.badDisp;
					}
				}
			} else {
#pragma omp for schedule(static)
				for (long i = 0; i < nb; i++) {
					prefetchBodies(bodies.data(), i, nb);
					integrate(i, mv2, E, md, bad);
				}
			}
#pragma omp critical(yadeNewtonReduce)
			{
				maxV2   = std::max(maxV2, mv2);
				maxDisp = std::max(maxDisp, md);
				badDisp = badDisp || bad;
				En.kin += E.kin, En.kinT += E.kinT, En.kinR += E.kinR, En.damp += E.damp, En.grav += E.grav;
			}
		}
	} else if (plain) {
		// (the energies summed in the order of the bodies, the general code's too: the same numbers as the general
		// code alone)
		auto        general = [&](long i) { integrate(i, maxV2, En, maxDisp, badDisp); };
		PlainResult r       = integratePlainBest(P, bodies.data(), 0, nb, F, T, general, En);
		maxV2 = std::max(maxV2, r.maxV2), maxDisp = std::max(maxDisp, r.maxDisp), badDisp = badDisp || r.badDisp;
	} else
		for (long i = 0; i < nb; i++) {
			prefetchBodies(bodies.data(), i, nb);
			integrate(i, maxV2, En, maxDisp, badDisp);
		}
	maxVelocitySq = maxV2;
	if (writeK) {
		if (badDisp) K.invalidate();
		else K.addMotion(maxDisp);
	}
	if (energy) {
		if (kinSplit) {
			sc.energy->addThreadSafe("kinTrans", En.kinT, true, kinTransIx);
			sc.energy->addThreadSafe("kinRot", En.kinR, true, kinRotIx);
		} else
			sc.energy->addThreadSafe("kinetic", En.kin, true, kinIx);
		if (damping != 0) sc.energy->addThreadSafe("nonviscDamp", En.damp, false, dampIx);
		if (gravity != Vector3r::Zero()) sc.energy->addThreadSafe("gravWork", En.grav, false, gravIx);
	}
}

}  // namespace yade
