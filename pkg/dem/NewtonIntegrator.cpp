#include "pkg/dem/NewtonIntegrator.hpp"
#include "core/Cell.hpp"
#include "lib/base/Lanes.hpp"
#include "pkg/common/Clump.hpp"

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
	// (T: Real, or Lanes for four bodies at once)
	template <class T> YADE_ALWAYS_INLINE T cundallDamped(T a, T v, T hdt, T dm, T dp) {
		const T x = a * (v + hdt * a);
		T       c = laneSelect(x > 0, dm, splat<T>(1));
		c         = laneSelect(x < 0, dp, c);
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
		if (!math::isfinite(d)) {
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
			const Real wn = math::sqrt(w2), x = h * wn;
			k = math::sin(x) / wn, c = math::cos(x);
		}
		const Vector3r v = k * w;
		ori              = Quaternionr(c, v[0], v[1], v[2]) * ori;
		const Real n = ori.norm();
		if (n > 0) ori.coeffs() *= 1 / n;  // (as normalize(): a zero quaternion stays zero)
	}
	// What one step of the common case needs: a free body (no blocked DOFs) with positive mass and inertia, damped,
	// rotating as a sphere, without permanent forces or a group mask.
	struct Homothety;
	struct PlainStep {
		Real     dt, dm, dp;  // dm, dp: Cundall's factor 1 - λ sgn(x) for x > 0 and x < 0
		Vector3r gravity;
		bool     dampGravity, exactAsphericalRot;
		bool     energy, kinSplit, damped;  // (damped: damping != 0)
		SphereKinematics::PosRad* pr;  // the scene's arrays to write (null: they are stale)
		SphereKinematics::VelAng* va;
		const Homothety*          homo;  // a deforming periodic cell's corrections, or null (then the aperiodic code)
	};
	// the energies of a step's bodies, summed in the order of the bodies
	struct StepEnergies {
		Real kin = 0, kinT = 0, kinR = 0, damp = 0, grav = 0;
	};
	// (the general code and the common case add the same terms with these)
	// a body's kinetic energies at the start of the step, with the mid-step velocities of the previous step
	YADE_ALWAYS_INLINE void addKinetic(const State& s, const Vector3r& vel, bool aspherical, bool kinSplit, StepEnergies& E) {
		const Real et = Real(0.5) * s.mass * vel.squaredNorm();
		Real       er;
		if (aspherical) {
			const Vector3r wl = s.ori.conjugate() * s.angVel;
			er                = Real(0.5) * wl.dot(s.inertia.cwiseProduct(wl));
		} else
			er = Real(0.5) * s.angVel.dot(s.inertia.cwiseProduct(s.angVel));
		if (kinSplit) E.kinT += et, E.kinR += er;
		else E.kin += et + er;
	}
	YADE_ALWAYS_INLINE void addKinetic(const State& s, bool aspherical, bool kinSplit, StepEnergies& E) { addKinetic(s, s.vel, aspherical, kinSplit, E); }
	// A periodic scene's homothetic deformation (Cell.homoDeform > 0): bodies follow the mean velocity field v = L x of
	// the cell's velocity gradient L. A body's velocity changes by ΔL x when L changes (ΔL from the previous step's L₀
	// to this step's L, x the position at the start of the step), and with homoDeform 2 by the convective term
	// L₀ v dt (v the velocity of the previous step: L₀ v dt = L₀ (x - x₀), the change of L₀ x over the last motion).
	// Damping and the kinetic energy see the fluctuating velocity v - L₀ x₀ (x₀ = x - v dt: Cell::fluctuationVel).
	struct Homothety {
		bool     on   = false;
		bool     conv = false;  // (homoDeform 2)
		Matrix3r dL = Matrix3r::Zero(), L0 = Matrix3r::Zero();
		Real     dt = 0;
		Vector3r kick(const Vector3r& x, const Vector3r& v) const {
			if (conv) return dL * x + L0 * v * dt;
			return dL * x;
		}
		Vector3r fluct(const Vector3r& x, const Vector3r& v) const { return Cell::fluctuationVel(x, v, L0, dt); }
	};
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
	// What a loop over the common case keeps: the largest squared velocity and displacement, a non-finite motion, and
	// the energies (e: summed in the order of the bodies; E: the caller's, which general() adds to)
	struct PlainSums {
		Real         maxV2   = 0;
		double       maxDisp = 0;
		bool         bad     = false;
		StepEnergies e;
	};
	// whether body b (at index i) is one of the common case
	YADE_ALWAYS_INLINE bool plainBody(const Body* b, long i, bool exact) {
		const State& s = *b->state;
		return s.blockedDOFs == 0 && s.isDamped && s.mass > 0 && s.inertia[0] > 0 && s.inertia[1] > 0 && s.inertia[2] > 0 && b->id == i &&
		       b->isStandalone() && !(exact && b->isAspherical());
	}
	// one body i of the loop: by the general code if it is not of the common case (peri: with P.homo's terms)
	template <bool energy, bool peri = false>
	YADE_ALWAYS_INLINE void plainStepOne(const PlainStep& P, const std::shared_ptr<Body>* bodies, long i, const Vector3r* F, const Vector3r* T,
	                                     const General& general, StepEnergies& E, PlainSums& S) {
		const Real     dt = P.dt, hdt = Real(0.5) * P.dt, dm = P.dm, dp = P.dp;
		const Vector3r g     = P.gravity;
		const bool     dampG = P.dampGravity, exact = P.exactAsphericalRot, kinSplit = P.kinSplit, damping = P.damped;
		const bool     gravity = g != Vector3r::Zero();
		auto           damped  = [hdt, dm, dp](Real a, Real v) { return cundallDamped(a, v, hdt, dm, dp); };
		StepEnergies&  e       = S.e;
		const Body*    b       = bodies[i].get();
		if (!b) return;
		State& s = *b->state;
		if (!plainBody(b, i, exact)) {
			if (energy) E = e;
			general(i);
			if (energy) e = E;
			return;
		}
		Vector3r fluct;  // (peri: the fluctuating velocity, which damping sees)
		if constexpr (peri) fluct = P.homo->fluct(s.pos, s.vel);
		const Vector3r& vd = peri ? fluct : s.vel;
		if (energy) {
			addKinetic(s, vd, b->isAspherical(), kinSplit, e);
			if (gravity) e.grav += -g.dot(s.vel) * s.mass * dt;
		}
		Vector3r la = F[i] / s.mass;
		if (dampG) la += g;
		const Vector3r undampedL = la;
		la = Vector3r(damped(la[0], vd[0]), damped(la[1], vd[1]), damped(la[2], vd[2]));
		if (energy && damping) e.damp += dampingWork(undampedL - la, Vector3r::Constant(s.mass), vd, dt);
		if (!dampG) la += g;
		Vector3r       vel       = s.vel + dt * la;
		if constexpr (peri) vel += P.homo->kick(s.pos, s.vel);
		Vector3r       aa        = T[i].cwiseQuotient(s.inertia);
		const Vector3r undampedA = aa;
		aa                       = Vector3r(damped(aa[0], s.angVel[0]), damped(aa[1], s.angVel[1]), damped(aa[2], s.angVel[2]));
		if (energy && damping) e.damp += dampingWork(undampedA - aa, s.inertia, s.angVel, dt);
		const Vector3r angVel = s.angVel + dt * aa;
		const Vector3r pos    = s.pos + vel * dt;
		s.vel = vel, s.angVel = angVel, s.pos = pos;
		rotateByAngVel(s.ori, angVel, dt);
		S.maxV2 = std::max(S.maxV2, vel.squaredNorm());
		if (P.pr) keepKinematics(P.pr[i], P.va[i], pos, vel, angVel, S.maxDisp, S.bad);
	}
	template <bool energy, bool peri = false>
	YADE_ALWAYS_INLINE PlainResult integratePlainBody(const PlainStep P, const std::shared_ptr<Body>* bodies, long begin, long end, const Vector3r* F,
	                                                  const Vector3r* T, const General& general, StepEnergies& E) {
		PlainSums S;
		S.e = E;
		for (long i = begin; i < end; i++) {
			prefetchBodies(bodies, i, end);
			plainStepOne<energy, peri>(P, bodies, i, F, T, general, E, S);
		}
		if (energy) E = S.e;
		return { S.maxV2, S.maxDisp, S.bad };
	}
#if defined(YADE_AVX2_CLONES)
	// whether the fields plainFour moves as rows of Reals are where it expects them (checked once)
	bool fourLayoutHolds() {
		State         s;
		const double* m = &s.mass;
		return s.pos.data() == m + 1 && s.vel.data() == m + 4 && s.angVel.data() == m + 7 && s.inertia.data() == m + 10 && s.ori.coeffs().data() == m + 14 &&
		       &s.ori.x() == m + 14 && &s.ori.w() == m + 17 && sizeof(Vector3r) == 3 * sizeof(double) && sizeof(SphereKinematics::PosRad) == 4 * sizeof(double) &&
		       sizeof(SphereKinematics::VelAng) == 8 * sizeof(double);
	}
	// rows v[0..3] of three Reals (contiguous) as three vectors (without reading past v[3])
	YADE_ALWAYS_INLINE YADE_TARGET_AVX2 void loadRows3(const Vector3r* v, Lanes& x, Lanes& y, Lanes& z) {
		Lanes a = _mm256_loadu_pd(v[0].data()), b = _mm256_loadu_pd(v[1].data()), c = _mm256_loadu_pd(v[2].data());
		Lanes d = _mm256_permute4x64_pd(_mm256_loadu_pd(v[3].data() - 1), 0x39);  // (v[2].z, v[3] rotated to v[3], v[2].z)
		transpose4(a, b, c, d);
		x = a, y = b, z = c;
	}
	// Four bodies of the common case at once, without energies: plainStepOne's operations on each of them in the lanes
	// of AVX2 registers, to the bit (Eigen's quaternion product and norm in the order of its SSE code). A lane whose
	// rotation needs sine and cosine (a half-angle beyond the Taylor series' cutoff) is rotated by rotateByAngVel; if
	// a lane is not kept in the arrays, or moved by a non-finite amount, keepKinematics takes the four one by one.
	// (lane-wise |a| for the energies' sums of absolute values)
	YADE_ALWAYS_INLINE Lanes laneAbs(Lanes x) { return laneSelect(x < 0, -x, x); }
	template <bool energy>
	YADE_TARGET_AVX2 void plainFour(const PlainStep& P, State* const* st, long i, const Vector3r* F, const Vector3r* T, Lanes& maxV2, Lanes& maxDisp, bool& bad,
	                                StepEnergies& e) {
		double* S[4] = { &st[0]->mass, &st[1]->mass, &st[2]->mass, &st[3]->mass };
		const double* const* Sc = const_cast<const double* const*>(S);
		const Lanes          dt = splat<Lanes>(P.dt), hdt = splat<Lanes>(Real(0.5) * P.dt), dm = splat<Lanes>(P.dm), dp = splat<Lanes>(P.dp);
		const Lanes          gx = splat<Lanes>(P.gravity[0]), gy = splat<Lanes>(P.gravity[1]), gz = splat<Lanes>(P.gravity[2]);
		Lanes                mass, px, py, pz, vx, vy, vz, wx, wy, wz, ix, iy;
		load4(Sc, 0, mass, px, py, pz), load4(Sc, 4, vx, vy, vz, wx), load4(Sc, 8, wy, wz, ix, iy);
		const Lanes iz { S[0][12], S[1][12], S[2][12], S[3][12] };
		Lanes       fx, fy, fz, tx, ty, tz;
		loadRows3(F + i, fx, fy, fz), loadRows3(T + i, tx, ty, tz);
		// translation, then rotation (velocities mid-step), positions
		Lanes lx = fx / mass, ly = fy / mass, lz = fz / mass;
		if (P.dampGravity) lx = lx + gx, ly = ly + gy, lz = lz + gz;
		const Lanes ulx = lx, uly = ly, ulz = lz;
		lx = cundallDamped(lx, vx, hdt, dm, dp), ly = cundallDamped(ly, vy, hdt, dm, dp), lz = cundallDamped(lz, vz, hdt, dm, dp);
		const Lanes cx = ulx - lx, cy = uly - ly, cz = ulz - lz;  // (what the damping took, for the energies)
		if (!P.dampGravity) lx = lx + gx, ly = ly + gy, lz = lz + gz;
		const Lanes nvx = vx + dt * lx, nvy = vy + dt * ly, nvz = vz + dt * lz;
		Lanes       ax = tx / ix, ay = ty / iy, az = tz / iz;
		const Lanes uax = ax, uay = ay, uaz = az;
		ax = cundallDamped(ax, wx, hdt, dm, dp), ay = cundallDamped(ay, wy, hdt, dm, dp), az = cundallDamped(az, wz, hdt, dm, dp);
		if (energy) {
			// plainStepOne's energies (addKinetic of a body rotating as a sphere, the gravity's work, dampingWork),
			// then added body after body
			const Lanes half = splat<Lanes>(0.5);
			const Lanes et   = half * mass * (vx * vx + vy * vy + vz * vz);
			const Lanes er   = half * (wx * (ix * wx) + wy * (iy * wy) + wz * (iz * wz));
			const Lanes gw   = -(gx * vx + gy * vy + gz * vz) * mass * dt;
			const Lanes dl   = ((laneAbs((cx * mass) * vx) + laneAbs((cy * mass) * vy)) + laneAbs((cz * mass) * vz)) * dt;
			const Lanes da   = ((laneAbs(((uax - ax) * ix) * wx) + laneAbs(((uay - ay) * iy) * wy)) + laneAbs(((uaz - az) * iz) * wz)) * dt;
			const bool  gravity = P.gravity != Vector3r::Zero();
			for (int k = 0; k < 4; k++) {
				if (P.kinSplit) e.kinT += et[k], e.kinR += er[k];
				else e.kin += et[k] + er[k];
				if (gravity) e.grav += gw[k];
				if (P.damped) e.damp += dl[k], e.damp += da[k];
			}
		}
		const Lanes nwx = wx + dt * ax, nwy = wy + dt * ay, nwz = wz + dt * az;
		const Lanes npx = px + nvx * dt, npy = py + nvy * dt, npz = pz + nvz * dt;
		store4(S, 1, npx, npy, npz, nvx), store4(S, 5, nvy, nvz, nwx, nwy);
#pragma GCC unroll 4
		for (int k = 0; k < 4; k++)
			S[k][9] = nwz[k];
		// rotateByAngVel
		const Real      h = Real(0.5) * P.dt;
		constexpr double cutoff = 0.01;  // (rotateByAngVel's for double)
		const Lanes     w2 = nwx * nwx + nwy * nwy + nwz * nwz, x2 = w2 * h * h;
		const Real      s3 = Real(1) / 6, s5 = Real(1) / 120, s7 = Real(1) / 5040;
		const Real      c2 = Real(1) / 2, c4 = Real(1) / 24, c6 = Real(1) / 720, c8 = Real(1) / 40320;
		const Lanes     kk = h * (Real(1) - x2 * (s3 - x2 * (s5 - x2 * s7)));
		const Lanes     c  = Real(1) - x2 * (c2 - x2 * (c4 - x2 * (c6 - x2 * c8)));
		const Lanes     qx = kk * nwx, qy = kk * nwy, qz = kk * nwz;
		Lanes           ox, oy, oz, ow;
		load4(Sc, 14, ox, oy, oz, ow);
		Lanes       rx = (c * ox + qy * oz) - (qz * oy - qx * ow), ry = (c * oy + qy * ow) + (qz * ox - qx * oz);
		Lanes       rz = (c * oz - qy * ox) + (qz * ow + qx * oy), rw = (c * ow - qy * oy) - (qz * oz + qx * ox);
		const Lanes n = laneSqrt((rx * rx + rz * rz) + (ry * ry + rw * rw)), inv = Real(1) / n;
		const LanesMask pos = n > 0, still = w2 == 0;
		rx = laneSelect(still, ox, laneSelect(pos, rx * inv, rx)), ry = laneSelect(still, oy, laneSelect(pos, ry * inv, ry));
		rz = laneSelect(still, oz, laneSelect(pos, rz * inv, rz)), rw = laneSelect(still, ow, laneSelect(pos, rw * inv, rw));
		store4(S, 14, rx, ry, rz, rw);
		const LanesMask taylor = x2 < Real(cutoff * cutoff);
		if (_mm256_movemask_pd(Lanes(taylor | still)) != 15)
			for (int k = 0; k < 4; k++)
				if (!taylor[k] && !still[k]) {
					Quaternionr q(ow[k], ox[k], oy[k], oz[k]);
					rotateByAngVel(q, Vector3r(nwx[k], nwy[k], nwz[k]), P.dt);
					st[k]->ori = q;
				}
		const Lanes v2 = nvx * nvx + nvy * nvy + nvz * nvz;
		maxV2          = laneSelect(maxV2 < v2, v2, maxV2);
		if (!P.pr) return;
		// keepKinematics
		double* R[4] = { P.pr[i].pos.data(), P.pr[i + 1].pos.data(), P.pr[i + 2].pos.data(), P.pr[i + 3].pos.data() };
		Lanes   qx0, qy0, qz0, rad;
		load4(const_cast<const double* const*>(R), 0, qx0, qy0, qz0, rad);
		const Lanes dx = npx - qx0, dy = npy - qy0, dz = npz - qz0, d = laneSqrt(dx * dx + dy * dy + dz * dz);
		if (_mm256_movemask_pd(Lanes((rad >= 0) & ((d - d) == 0))) == 15) {
			maxDisp    = laneSelect(maxDisp < d, d, maxDisp);
			double* V[4] = { P.va[i].vel.data(), P.va[i + 1].vel.data(), P.va[i + 2].vel.data(), P.va[i + 3].vel.data() };
			store4(R, 0, npx, npy, npz, rad), store4(V, 0, nvx, nvy, nvz, nwx), store2(V, 4, nwy, nwz);
			return;
		}
		double md = 0;
		for (int k = 0; k < 4; k++)
			keepKinematics(P.pr[i + k], P.va[i + k], Vector3r(npx[k], npy[k], npz[k]), Vector3r(nvx[k], nvy[k], nvz[k]), Vector3r(nwx[k], nwy[k], nwz[k]), md, bad);
		maxDisp = laneSelect(maxDisp < md, splat<Lanes>(md), maxDisp);
	}
	YADE_ALWAYS_INLINE YADE_TARGET_AVX2 Real laneMax(Lanes x) { return std::max(std::max(std::max(x[0], x[1]), x[2]), x[3]); }
	// the common case, four bodies at a time where all four are of it (with the energies: and not aspherical)
	template <bool energy>
	YADE_TARGET_AVX2 PlainResult integrateFoursAvx2(const PlainStep P, const std::shared_ptr<Body>* bodies, long begin, long end, const Vector3r* F,
	                                                const Vector3r* T, const General& general, StepEnergies& E) {
		PlainSums S;
		S.e = E;
		Lanes     maxV2 {}, maxDisp {};
		long      i = begin;
		for (; i + 4 <= end; i += 4) {
			for (int k = 0; k < 4; k++)
				prefetchBodies(bodies, i + k, end);
			const Body* b[4] = { bodies[i].get(), bodies[i + 1].get(), bodies[i + 2].get(), bodies[i + 3].get() };
			if (b[0] && b[1] && b[2] && b[3] && plainBody(b[0], i, P.exactAsphericalRot) && plainBody(b[1], i + 1, P.exactAsphericalRot) &&
			    plainBody(b[2], i + 2, P.exactAsphericalRot) && plainBody(b[3], i + 3, P.exactAsphericalRot) &&
			    !(energy && (b[0]->isAspherical() || b[1]->isAspherical() || b[2]->isAspherical() || b[3]->isAspherical()))) {
				State* st[4] = { b[0]->state.get(), b[1]->state.get(), b[2]->state.get(), b[3]->state.get() };
				plainFour<energy>(P, st, i, F, T, maxV2, maxDisp, S.bad, S.e);
			} else
				for (int k = 0; k < 4; k++)
					plainStepOne<energy>(P, bodies, i + k, F, T, general, E, S);
		}
		for (; i < end; i++)
			plainStepOne<energy>(P, bodies, i, F, T, general, E, S);
		if (energy) E = S.e;
		return { std::max(S.maxV2, laneMax(maxV2)), std::max(S.maxDisp, double(laneMax(maxDisp))), S.bad };
	}
#endif
	PlainResult integratePlain(const PlainStep P, const std::shared_ptr<Body>* bodies, long begin, long end, const Vector3r* F, const Vector3r* T,
	                           const General& general, StepEnergies& E) {
		if (P.homo)  // (a deforming periodic cell: one at a time, with its terms)
			return P.energy ? integratePlainBody<true, true>(P, bodies, begin, end, F, T, general, E)
			                : integratePlainBody<false, true>(P, bodies, begin, end, F, T, general, E);
		return P.energy ? integratePlainBody<true>(P, bodies, begin, end, F, T, general, E)
		                : integratePlainBody<false>(P, bodies, begin, end, F, T, general, E);
	}
#if defined(YADE_AVX2_CLONES)
	// the same compiled for AVX2 (lib/base/Math.hpp)
	YADE_TARGET_AVX2 PlainResult integratePlainAvx2(const PlainStep P, const std::shared_ptr<Body>* bodies, long begin, long end,
	                                                               const Vector3r* F, const Vector3r* T, const General& general, StepEnergies& E) {
		static const bool four = fourLayoutHolds();
		if (P.homo)
			return P.energy ? integratePlainBody<true, true>(P, bodies, begin, end, F, T, general, E)
			                : integratePlainBody<false, true>(P, bodies, begin, end, F, T, general, E);
		if (P.energy)
			return four ? integrateFoursAvx2<true>(P, bodies, begin, end, F, T, general, E) : integratePlainBody<true>(P, bodies, begin, end, F, T, general, E);
		return four ? integrateFoursAvx2<false>(P, bodies, begin, end, F, T, general, E) : integratePlainBody<false>(P, bodies, begin, end, F, T, general, E);
	}
#endif
	PlainResult integratePlainBest(const PlainStep P, const std::shared_ptr<Body>* bodies, long begin, long end, const Vector3r* F, const Vector3r* T,
	                               const General& general, StepEnergies& E) {
#if defined(YADE_AVX2_CLONES)
		if (useAvx2()) return integratePlainAvx2(P, bodies, begin, end, F, T, general, E);
#endif
		return integratePlain(P, bodies, begin, end, F, T, general, E);
	}
	// A clump (§2.1 "Clumps"): its members' forces and torques added to its own, F_c = Σ F_i, T_c = Σ r_i × F_i + T_i
	// (r_i from the clump's centroid, before the motion); the sums are left in the clump's entry of the force container
	// (force + permanent force there: the whole of it, as O.forces.f(clumpId) shows)
	void addClumpForces(const Body& b, const std::vector<std::shared_ptr<Body>>& bodies, ForceContainer& fc, bool usePerm, Vector3r& f, Vector3r& m) {
		const Clump& c  = static_cast<const Clump&>(*b.shape);
		const State& cs = *b.state;
		const size_t nb = bodies.size();
		Vector3r     sf = fc.getForce(b.id), st = fc.getTorque(b.id);
		for (const int id : c.memberIds) {
			if (size_t(id) >= nb || !bodies[id]) continue;
			Vector3r fi = fc.getForce(id), ti = fc.getTorque(id);
			if (usePerm) fi += fc.getPermForce(id), ti += fc.getPermTorque(id);
			sf += fi;
			st += ti + (bodies[id]->state->pos - cs.pos).cross(fi);
		}
		if (size_t(b.id) < fc.size()) fc.forceData(0)[b.id] = sf, fc.torqueData(0)[b.id] = st;
		f = sf, m = st;
		if (usePerm) f += fc.getPermForce(b.id), m += fc.getPermTorque(b.id);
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

	// the periodic cell: the velocity gradient assigned since the last step takes effect now (Cell.velGrad: deferred to
	// here, after the contact laws), and the bodies follow the change of its mean field (Homothety)
	Homothety homo;
	if (sc.isPeriodic && sc.cell) {
		Cell& cell = *sc.cell;
		cell.applyNextVelGrad();
		// (a cell that does not deform, now and in the previous step: nothing to add, the common case's code as in an
		// aperiodic scene)
		if (cell.homoDeform > 0 && !(prevVelGrad == Matrix3r::Zero() && cell.velGrad == Matrix3r::Zero())) {
			homo.on = true, homo.conv = cell.homoDeform == 2, homo.dt = dt;
			homo.L0 = prevVelGrad, homo.dL = cell.velGrad - prevVelGrad;
		}
		prevVelGrad = cell.velGrad;
	}

	auto integrate = [&](long i, Real& mv2, StepEnergies& E, double& md, bool& bad) {
		const auto& bp = bodies[i];
		if (!bp || bp->isClumpMember()) return;  // (its clump moves it)
		Body&    b = *bp;
		State&   s = *b.state;
		Vector3r f = sc.forces.getForce(b.id), m = sc.forces.getTorque(b.id);
		if (usePerm) f += sc.forces.getPermForce(b.id), m += sc.forces.getPermTorque(b.id);
		if (b.isClump()) addClumpForces(b, bodies, sc.forces, usePerm, f, m);
		const Vector3r vf = homo.on ? homo.fluct(s.pos, s.vel) : s.vel;  // (what damping sees)
		if (energy) {
			addKinetic(s, vf, b.isAspherical(), kinSplit, E);
			if (gravity != Vector3r::Zero() && s.blockedDOFs != State::DOF_ALL) E.grav += -gravity.dot(s.vel) * s.mass * dt;
		}
		if (s.blockedDOFs != State::DOF_ALL && s.mass > 0) {
			// translation
			Vector3r linAccel = f / s.mass;
			if (dampGravity) linAccel += gravity;
			if (damping != 0 && s.isDamped) {
				Vector3r undamped = linAccel;
				cundallDamp(dt, damping, vf, linAccel);
				if (energy) E.damp += dampingWork(undamped - linAccel, Vector3r::Constant(s.mass), vf, dt);
			}
			if (!dampGravity) linAccel += gravity;
			const Vector3r v0 = s.vel;
			s.vel += dt * blockedZero(linAccel, s.blockedDOFs, 0);
			if (homo.on) s.vel += blockedZero(homo.kick(s.pos, v0), s.blockedDOFs, 0);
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
				if (damping != 0 && s.isDamped) {  // first-order form: the angular acceleration is not known in global axes
					const Vector3r undamped = M;
					for (int k = 0; k < 3; k++)
						M[k] *= 1 - damping * math::sign(M[k] * s.angVel[k]);
					if (energy) E.damp += dampingWork(undamped - M, Vector3r::Ones(), s.angVel, dt);
				}
				asphericalRotate(s, blockedZero(M, s.blockedDOFs, 3), dt);
			} else
				rotateByAngVel(s.ori, s.angVel, dt);
			mv2 = std::max(mv2, s.vel.squaredNorm());
		}
		if (writeK) keepKinematics(K.pr[i], K.va[i], s.pos, s.vel, s.angVel, md, bad);
		if (b.isClump()) {
			// the members where the clump puts them: their relative positions and orientations in its local axes kept,
			// their velocities those of the rigid motion (the only thread that writes them: members are not moved alone)
			const Clump& c = static_cast<const Clump&>(*b.shape);
			for (size_t k = 0; k < c.memberIds.size(); k++) {
				const int id = c.memberIds[k];
				if (id < 0 || id >= nb || !bodies[id]) continue;
				State&         ms = *bodies[id]->state;
				const Vector3r r  = s.ori * c.relPos[k];
				ms.pos            = s.pos + r;
				ms.ori            = s.ori * c.memberOri(k);
				ms.vel            = s.vel + s.angVel.cross(r);
				ms.angVel         = s.angVel;
				mv2               = std::max(mv2, ms.vel.squaredNorm());
				if (writeK) keepKinematics(K.pr[id], K.va[id], ms.pos, ms.vel, ms.angVel, md, bad);
			}
		}
	};

	// the common case (see integratePlain): all bodies of a step without permanent forces or a group mask
	const bool      plain = !usePerm && mask <= 0;
	const PlainStep P { dt,     1 - damping, 1 + damping,  gravity,     dampGravity, exactAsphericalRot, energy, kinSplit, damping != 0,
                            writeK ? K.pr.data() : nullptr, writeK ? K.va.data() : nullptr, homo.on ? &homo : nullptr };
	const Vector3r* F = sc.forces.forceData(0);
	const Vector3r* T = sc.forces.torqueData(0);
	const int nThreads = ompThreads > 0 ? ompThreads : omp_get_max_threads();
	if (nThreads > 1 && nb > 2000) {
		constexpr long            chunk = 256;
		std::unique_ptr<Cursor[]> cursors(new Cursor[nThreads]);  // (per part: the next chunk's offset in it)
		// The energies are summed per chunk (plain) or per thread (static parts), then in the order of the chunks or
		// threads: the same numbers in every run with this number of threads, whichever thread took which chunk.
		std::vector<StepEnergies> partE(energy ? (plain ? nb / chunk + nThreads + 1 : nThreads) : 0);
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
				StepEnergies* sums    = &E;  // (the chunk's, where the energies are tracked)
				const General general = [&](long i) { integrate(i, mv2, *sums, md, bad); };
				const int     t = omp_get_thread_num(), k = omp_get_num_threads();
				for (int d = 0; d < k; d++) {
					const int  l  = (t + d) % k;
					const long lo = nb * l / k, hi = nb * (l + 1) / k;
					long       first = 0;  // (the index of the part's first chunk)
					for (int j = 0; energy && j < l; j++)
						first += (nb * (j + 1) / k - nb * j / k + chunk - 1) / chunk;
					for (long c; (c = lo + cursors[l].next.fetch_add(chunk, std::memory_order_relaxed)) < hi;) {
						if (energy) sums = &partE[first + (c - lo) / chunk];
						PlainResult r = integratePlainBest(P, bodies.data(), c, std::min(hi, c + chunk), F, T, general, *sums);
						mv2 = std::max(mv2, r.maxV2), md = std::max(md, r.maxDisp), bad = bad || r.badDisp;
					}
				}
			} else {
#pragma omp for schedule(static)
				for (long i = 0; i < nb; i++) {
					prefetchBodies(bodies.data(), i, nb);
					integrate(i, mv2, E, md, bad);
				}
				if (energy) partE[omp_get_thread_num()] = E;
			}
#pragma omp critical(yadeNewtonReduce)
			{
				maxV2   = std::max(maxV2, mv2);
				maxDisp = std::max(maxDisp, md);
				badDisp = badDisp || bad;
			}
		}
		for (const StepEnergies& E : partE)
			En.kin += E.kin, En.kinT += E.kinT, En.kinR += E.kinR, En.damp += E.damp, En.grav += E.grav;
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
