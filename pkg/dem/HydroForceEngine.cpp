#include "pkg/dem/HydroForceEngine.hpp"
#include "pkg/common/Shapes.hpp"

#include <algorithm>
#include <cmath>

namespace yade {

YADE_PLUGIN(HydroForceEngine)

namespace {
	const Sphere* sphereOf(const Body* b) { return b && b->shape ? dynamic_cast<const Sphere*>(b->shape.get()) : nullptr; }
	// the volume of the sphere (centre height zc, radius r) between the planes z = a and z = b
	Real sliceVolume(Real zc, Real r, Real a, Real b) {
		const Real s0 = std::max(a, zc - r) - zc, s1 = std::min(b, zc + r) - zc;
		if (!(s1 > s0)) return 0;
		return math::pi * ((r * r * s1 - s1 * s1 * s1 / 3) - (r * r * s0 - s0 * s0 * s0 / 3));
	}
	// a profile of n values: kept when it has them, else n zeros
	void sized(std::vector<Real>& v, size_t n) {
		if (v.size() != n) v.assign(n, 0);
	}
}  // namespace

void HydroForceEngine::checkProfiles(const char* who) const {
	if (!(deltaZ > 0) || !math::isfinite(deltaZ)) throw ValueError(std::string("HydroForceEngine.") + who + ": deltaZ (the height of a cell) must be positive.");
	if (nCell < 1) throw ValueError(std::string("HydroForceEngine.") + who + ": nCell must be at least 1.");
	if (vxFluid.size() != size_t(nCell) + 1)
		throw ValueError(std::string("HydroForceEngine.") + who + ": vxFluid has " + std::to_string(vxFluid.size()) + " values; it needs nCell+1 = " +
		                 std::to_string(nCell + 1) + " (the fluid velocity at the nodes zRef + i deltaZ; initialization() makes them).");
	if (!phiPart.empty() && phiPart.size() != size_t(nCell))
		throw ValueError(std::string("HydroForceEngine.") + who + ": phiPart has " + std::to_string(phiPart.size()) + " values; it needs nCell = " +
		                 std::to_string(nCell) + " (or none: no hindrance).");
}

Real HydroForceEngine::fluidVelocityAt(Real z) const {
	const Real s = (z - zRef) / deltaZ;
	if (!(s > 0)) return vxFluid.front();
	if (!(s < nCell)) return vxFluid.back();
	const int  i = int(math::floor(s));
	const Real f = s - i;
	return vxFluid[i] + (vxFluid[i + 1] - vxFluid[i]) * f;
}

Vector3r HydroForceEngine::fluidForce(const Body& b, Real r, Vector3r* dragOut) const {
	if (dragOut) *dragOut = Vector3r::Zero();
	const State& s = *b.state;
	const Real   z = s.pos[2];
	if (!(z >= zRef && z <= zRef + nCell * deltaZ)) return Vector3r::Zero();  // (not in the fluid)
	const int  cell = std::min(nCell - 1, int(math::floor((z - zRef) / deltaZ)));
	const Real phi  = phiPart.empty() ? Real(0) : std::min(std::max(phiPart[cell], Real(0)), phiMax);
	Vector3r   uf(fluidVelocityAt(z), 0, 0);
	if (velFluct && size_t(b.id) < vFluctX.size() && size_t(b.id) < vFluctY.size() && size_t(b.id) < vFluctZ.size())
		uf += Vector3r(vFluctX[b.id], vFluctY[b.id], vFluctZ[b.id]);
	const Vector3r dv = uf - s.vel;
	const Real     A  = math::pi * r * r, nu = viscoDyn / densFluid;
	// 1/2 Cd A rho |dv| dv with Cd = (0.44 + 24 nu/(|dv| d)) (1-phi)^-expoRZ: (0.44 |dv| + 24 nu/d) stays finite at dv = 0
	const Vector3r drag = (Real(0.5) * A * densFluid * (Real(0.44) * dv.norm() + 24 * nu / (2 * r)) * math::pow(1 - phi, -expoRZ)) * dv;
	Vector3r       F    = drag;
	if (lift) {
		const Real vx = s.vel[0], top = fluidVelocityAt(z + r) - vx, bottom = fluidVelocityAt(z - r) - vx;
		F[2] += Real(0.5) * Cl * A * densFluid * (top * top - bottom * bottom);
	}
	const Real V = Real(4) / 3 * math::pi * r * r * r;
	if (steadyFlow) F[2] -= densFluid * V * gravity[2];  // (the wall-normal part only: doc/decisions.md)
	else F -= densFluid * V * gravity;
	if (dragOut) *dragOut = drag;
	return F;
}

void HydroForceEngine::action() {
	checkIds();
	checkProfiles("action");
	Scene&      sc     = *scene;
	const auto& bodies = sc.bodies->body;
	sc.forces.resize(bodies.size());
	for (const int id : ids)
		if (const Sphere* sp = sphereOf(bodies[id].get())) sc.forces.addForce(id, fluidForce(*bodies[id], sp->radius));
	if (!lubrication) return;
	// lubrication between two spheres of ids near each other (an interaction of the collider, real or potential):
	// -6 pi eta R*^2 v_n / (delta + roughness) along the normal, delta the gap (0 when they touch), R* = r1 r2/(r1+r2)
	std::vector<char> in(bodies.size(), 0);
	for (const int id : ids)
		in[id] = 1;
	for (const auto& I : *sc.interactions) {
		if (!I || !in[I->id1] || !in[I->id2]) continue;
		const Body *b1 = bodies[I->id1].get(), *b2 = bodies[I->id2].get();
		const Sphere *s1 = sphereOf(b1), *s2 = sphereOf(b2);
		if (!s1 || !s2) continue;
		const Vector3r d    = b2->state->pos - b1->state->pos;
		const Real     dist = d.norm();
		if (!(dist > 0)) continue;
		const Vector3r n     = d / dist;
		const Real     gap   = std::max(Real(0), dist - s1->radius - s2->radius);
		const Real     vn    = (b2->state->vel - b1->state->vel).dot(n);
		const Real     R     = s1->radius * s2->radius / (s1->radius + s2->radius);
		const Vector3r F     = (-6 * math::pi * viscoDyn * R * R * vn / (gap + roughnessPartScale)) * n;  // (on #2)
		sc.forces.addForce(I->id2, F);
		sc.forces.addForce(I->id1, -F);
	}
}

void HydroForceEngine::initialization() {
	if (!(deltaZ > 0) || !math::isfinite(deltaZ)) throw ValueError("HydroForceEngine.initialization: set deltaZ (the height of a cell, positive) first.");
	if (nCell < 1) throw ValueError("HydroForceEngine.initialization: nCell must be at least 1.");
	const size_t n = size_t(nCell);
	sized(vxFluid, n + 1);
	for (auto* v : { &phiPart, &vxPart, &vyPart, &vzPart, &averageDrag, &taufsi, &turbulentViscosity, &ReynoldStresses, &convAcc, &phiPart1, &phiPart2, &vxPart1,
	                 &vxPart2, &vyPart1, &vyPart2, &vzPart1, &vzPart2, &averageDrag1, &averageDrag2 })
		sized(*v, n);
	if (vPart.size() != n) vPart.assign(n, Vector3r::Zero());
	const size_t nb = scene->bodies->size();
	for (auto* v : { &vFluctX, &vFluctY, &vFluctZ, &fluctTime })
		if (v->size() < nb) v->resize(nb, 0);
	if (!(vCell > 0)) {
		// the horizontal extent of the spheres of ids, times the cell's height
		const Real inf = std::numeric_limits<Real>::infinity();
		Real       xa = inf, xb = -inf, ya = inf, yb = -inf;
		for (const int id : ids) {
			if (id < 0 || size_t(id) >= nb) continue;
			const Body* b = (*scene->bodies)[id].get();
			if (const Sphere* s = sphereOf(b)) {
				const Vector3r& p = b->state->pos;
				xa = std::min(xa, p[0] - s->radius), xb = std::max(xb, p[0] + s->radius);
				ya = std::min(ya, p[1] - s->radius), yb = std::max(yb, p[1] + s->radius);
			}
		}
		if (xb > xa && yb > ya) vCell = (xb - xa) * (yb - ya) * deltaZ;
	}
	history.clear();
}

void HydroForceEngine::computeRadiusParts() {
	std::vector<Real> r;
	for (const int id : ids)
		if (id >= 0 && size_t(id) < scene->bodies->size())
			if (const Sphere* s = sphereOf((*scene->bodies)[id].get())) r.push_back(s->radius);
	std::sort(r.begin(), r.end());
	r.erase(std::unique(r.begin(), r.end()), r.end());
	radiusParts = r;
}

void HydroForceEngine::averageProfile() {
	checkIds();
	if (!(deltaZ > 0) || !math::isfinite(deltaZ)) throw ValueError("HydroForceEngine.averageProfile: deltaZ (the height of a cell) must be positive.");
	if (nCell < 1) throw ValueError("HydroForceEngine.averageProfile: nCell must be at least 1.");
	if (!(vCell > 0)) throw ValueError("HydroForceEngine.averageProfile: vCell (the volume of an averaging cell) must be positive: set it, or call initialization().");
	const size_t n         = size_t(nCell);
	const bool   withDrag  = vxFluid.size() == n + 1 && (phiPart.empty() || phiPart.size() == n);
	const auto&  bodies    = scene->bodies->body;
	if (enableMultiClassAverage && radiusParts.empty()) computeRadiusParts();
	const size_t nClass = enableMultiClassAverage ? radiusParts.size() : 0;
	// per cell: volume, volume x (vx, vy, vz, drag x), the drag per unit volume; the same for the two sizes and the classes
	std::vector<Real> V(n), Vx(n), Vy(n), Vz(n), Vd(n), dragDensity(n);
	std::vector<Real> V1(n), Vx1(n), Vy1(n), Vz1(n), Vd1(n), V2(n), Vx2(n), Vy2(n), Vz2(n), Vd2(n);
	std::vector<Real> mV(n * nClass), mVx(n * nClass), mVy(n * nClass), mVz(n * nClass), mVd(n * nClass);
	auto              sameRadius = [](Real a, Real b) { return math::abs(a - b) <= Real(1e-6) * std::max(math::abs(a), math::abs(b)); };
	for (const int id : ids) {
		const Body*   b = bodies[id].get();
		const Sphere* s = sphereOf(b);
		if (!s) continue;
		const Real      r = s->radius, zc = b->state->pos[2], Vp = Real(4) / 3 * math::pi * r * r * r;
		const Vector3r& v = b->state->vel;
		Vector3r        drag(0, 0, 0);
		if (withDrag) fluidForce(*b, r, &drag);
		int lo, hi;
		if (pointParticleAverage) lo = hi = int(math::floor((zc - zRef) / deltaZ));
		else lo = int(math::floor((zc - r - zRef) / deltaZ)), hi = int(math::floor((zc + r - zRef) / deltaZ));
		lo = std::max(lo, 0), hi = std::min(hi, nCell - 1);
		const int cls = nClass ? int(std::lower_bound(radiusParts.begin(), radiusParts.end(), r) - radiusParts.begin()) : -1;
		for (int i = lo; i <= hi; i++) {
			const Real w = pointParticleAverage ? Vp : sliceVolume(zc, r, zRef + i * deltaZ, zRef + (i + 1) * deltaZ);
			if (!(w > 0)) continue;
			V[i] += w, Vx[i] += w * v[0], Vy[i] += w * v[1], Vz[i] += w * v[2], Vd[i] += w * drag[0];
			dragDensity[i] += w / Vp * drag[0] / vCell;
			if (twoSize && sameRadius(r, radiusPart1)) V1[i] += w, Vx1[i] += w * v[0], Vy1[i] += w * v[1], Vz1[i] += w * v[2], Vd1[i] += w * drag[0];
			if (twoSize && sameRadius(r, radiusPart2)) V2[i] += w, Vx2[i] += w * v[0], Vy2[i] += w * v[1], Vz2[i] += w * v[2], Vd2[i] += w * drag[0];
			if (cls >= 0 && size_t(cls) < nClass && sameRadius(radiusParts[cls], r)) {
				const size_t k = size_t(cls) * n + i;
				mV[k] += w, mVx[k] += w * v[0], mVy[k] += w * v[1], mVz[k] += w * v[2], mVd[k] += w * drag[0];
			}
		}
	}
	auto mean = [](const std::vector<Real>& num, const std::vector<Real>& den) {
		std::vector<Real> r(num.size());
		for (size_t i = 0; i < num.size(); i++)
			r[i] = den[i] > 0 ? num[i] / den[i] : Real(0);
		return r;
	};
	auto fraction = [this](const std::vector<Real>& vol) {
		std::vector<Real> r(vol.size());
		for (size_t i = 0; i < vol.size(); i++)
			r[i] = vol[i] / vCell;
		return r;
	};
	std::vector<Real> phi = fraction(V), vx = mean(Vx, V), vy = mean(Vy, V), vz = mean(Vz, V), dr = mean(Vd, V), tau(n, 0);
	for (size_t i = 0; i < n; i++) {
		// the drag per unit volume over rho (u_f - v_x), at the cell's centre: the fluid resolution's implicit drag term
		const Real du = withDrag ? fluidVelocityAt(zRef + (Real(i) + Real(0.5)) * deltaZ) - vx[i] : Real(0);
		tau[i]        = math::abs(du) > Real(1e-12) ? std::max(Real(0), dragDensity[i] / (densFluid * du)) : Real(0);
	}
	if (nbAverageT > 0) {
		// the mean of the last nbAverageT evaluations
		std::vector<Real> now;
		for (auto* p : { &phi, &vx, &vy, &vz, &dr, &tau })
			now.insert(now.end(), p->begin(), p->end());
		if (!history.empty() && history.front().size() != now.size()) history.clear();
		history.push_back(now);
		while (history.size() > size_t(nbAverageT))
			history.erase(history.begin());
		std::vector<Real> m(now.size(), 0);
		for (const auto& h : history)
			for (size_t k = 0; k < m.size(); k++)
				m[k] += h[k] / Real(history.size());
		std::vector<Real>* outs[] = { &phi, &vx, &vy, &vz, &dr, &tau };
		for (int j = 0; j < 6; j++)
			std::copy(m.begin() + j * n, m.begin() + (j + 1) * n, outs[j]->begin());
	}
	phiPart = phi, vxPart = vx, vyPart = vy, vzPart = vz, averageDrag = dr, taufsi = tau;
	vPart.resize(n);
	for (size_t i = 0; i < n; i++)
		vPart[i] = Vector3r(vx[i], vy[i], vz[i]);
	if (twoSize) {
		phiPart1 = fraction(V1), vxPart1 = mean(Vx1, V1), vyPart1 = mean(Vy1, V1), vzPart1 = mean(Vz1, V1), averageDrag1 = mean(Vd1, V1);
		phiPart2 = fraction(V2), vxPart2 = mean(Vx2, V2), vyPart2 = mean(Vy2, V2), vzPart2 = mean(Vz2, V2), averageDrag2 = mean(Vd2, V2);
	}
	if (enableMultiClassAverage) {
		multiPhiPart = fraction(mV), multiVxPart = mean(mVx, mV), multiVyPart = mean(mVy, mV), multiVzPart = mean(mVz, mV), multiDragPart = mean(mVd, mV);
	}
}

void HydroForceEngine::fluidResolution(Real tfin, Real dt) {
	if (!(dt > 0) || !math::isfinite(dt)) throw ValueError("HydroForceEngine.fluidResolution: the time step (second argument) must be positive.");
	if (!(tfin >= 0) || !math::isfinite(tfin)) throw ValueError("HydroForceEngine.fluidResolution: the duration (first argument) must be non-negative.");
	if (!(deltaZ > 0) || !math::isfinite(deltaZ)) throw ValueError("HydroForceEngine.fluidResolution: deltaZ (the height of a cell) must be positive.");
	if (nCell < 1) throw ValueError("HydroForceEngine.fluidResolution: nCell must be at least 1.");
	if (ilm < 0 || ilm > 2) throw ValueError("HydroForceEngine.fluidResolution: ilm must be 0, 1 or 2 (the documented mixing lengths), not " + std::to_string(ilm) + ".");
	if (iusl != 0 && iusl != 1) throw ValueError("HydroForceEngine.fluidResolution: iusl must be 0 (Dirichlet) or 1 (Neumann).");
	if (fluidWallFriction) throw std::runtime_error("HydroForceEngine.fluidResolution: fluidWallFriction: the wall-friction sink term is not documented and not available in this version.");
	if (viscousSubLayer) throw std::runtime_error("HydroForceEngine.fluidResolution: viscousSubLayer: the viscous sublayer resolution is not documented and not available in this version.");
	if (!(densFluid > 0) || !(viscoDyn > 0)) throw ValueError("HydroForceEngine.fluidResolution: densFluid and viscoDyn must be positive.");
	const int  n = nCell;
	const Real dz = deltaZ, rho = densFluid, h = n * dz;
	sized(vxFluid, size_t(n) + 1);
	// cell values (missing profiles: no particles)
	auto cellOf = [n](const std::vector<Real>& v, int c) { return v.size() == size_t(n) ? v[c] : Real(0); };
	std::vector<Real> phiC(n), etaC(n), lm(n);
	for (int c = 0; c < n; c++) {
		phiC[c] = std::min(std::max(cellOf(phiPart, c), Real(0)), phiMax);
		etaC[c] = irheolf == 1 ? viscoDyn * (1 + Real(2.5) * phiC[c]) : viscoDyn;
	}
	// mixing length at the cells' centres
	Real integral = 0;  // (ilm 2: kappa times the integral of (phiMax - phi)/phiMax from the ground)
	for (int c = 0; c < n; c++) {
		const Real zc = (c + Real(0.5)) * dz, clear = std::max(Real(0), phiMax - phiC[c]) / phiMax;
		if (ilm == 0) lm[c] = kappa * zc;
		else if (ilm == 1) lm[c] = kappa * zc * math::sqrt(std::max(Real(0), 1 - zc / h));
		else lm[c] = kappa * (integral + clear * dz / 2);
		integral += clear * dz;
	}
	// node values: averages of the cells around (one cell at the ends)
	auto nodeOf = [n, &cellOf](const std::vector<Real>& v, int i) {
		if (i == 0) return cellOf(v, 0);
		if (i == n) return cellOf(v, n - 1);
		return (cellOf(v, i - 1) + cellOf(v, i)) / 2;
	};
	std::vector<Real> epsN(n + 1), betaN(n + 1), vxN(n + 1), srcN(n + 1);
	for (int i = 0; i <= n; i++) {
		const Real phiN = i == 0 ? phiC[0] : (i == n ? phiC[n - 1] : (phiC[i - 1] + phiC[i]) / 2);
		epsN[i]         = 1 - phiN;
		betaN[i]        = rho * nodeOf(taufsi, i);
		vxN[i]          = nodeOf(vxPart, i);
		// the sources per unit volume: gravity along x, the pressure gradient, the convective acceleration
		srcN[i] = epsN[i] * (rho * gravity[0] - dpdx) - (convAccOption ? rho * epsN[i] * nodeOf(convAcc, i) : Real(0));
	}
	std::vector<Real>& u = vxFluid;
	u[0]                 = 0;  // (no slip at the ground)
	if (iusl == 0) u[n] = uTop;
	std::vector<Real> D(n), etaT(n), a(n + 1), b(n + 1), c(n + 1), d(n + 1);
	auto              turbulent = [&]() {
                for (int k = 0; k < n; k++) {
                        const Real g = (u[k + 1] - u[k]) / dz;
                        etaT[k]      = iturbu ? rho * lm[k] * lm[k] * math::abs(g) : Real(0);
                        D[k]         = (1 - phiC[k]) * (etaC[k] + etaT[k]);
                }
	};
	const long steps = long(math::floor(tfin / dt + Real(0.5)));
	for (long st = 0; st < steps; st++) {
		turbulent();  // (the turbulent viscosity of the last step: lagged)
		// implicit in u: for the nodes 1..last (last = n with the free surface, n-1 with u_n fixed)
		const int last = iusl == 1 ? n : n - 1;
		for (int i = 1; i <= last; i++) {
			const bool top = i == n;
			const Real w   = top ? dz / 2 : dz;  // (the top node has half a cell)
			const Real m   = rho * epsN[i] * w / dt;
			a[i]           = -D[i - 1] / dz;
			c[i]           = top ? Real(0) : -D[i] / dz;
			b[i]           = m + D[i - 1] / dz + (top ? Real(0) : D[i] / dz) + w * betaN[i];
			d[i]           = m * u[i] + w * (srcN[i] + betaN[i] * vxN[i]);
			if (i == last && !top) d[i] -= c[i] * u[n];  // (u_n fixed: Dirichlet)
		}
		// Thomas algorithm (u_0 = 0 is known: a[1] u_0 drops)
		for (int i = 2; i <= last; i++) {
			const Real f = a[i] / b[i - 1];
			b[i] -= f * c[i - 1];
			d[i] -= f * d[i - 1];
		}
		u[last] = d[last] / b[last];
		for (int i = last - 1; i >= 1; i--)
			u[i] = (d[i] - c[i] * u[i + 1]) / b[i];
	}
	turbulent();
	turbulentViscosity.assign(etaT.begin(), etaT.end());
	ReynoldStresses.resize(n);
	for (int k = 0; k < n; k++) {
		const Real g       = (u[k + 1] - u[k]) / dz;
		ReynoldStresses[k] = iturbu ? rho * lm[k] * lm[k] * math::abs(g) * g : Real(0);
	}
}

void HydroForceEngine::fluctuate(bool zDependent) {
	checkIds();
	if (!(deltaZ > 0) || nCell < 1) throw ValueError("HydroForceEngine.turbulentFluctuation: deltaZ and nCell must be set.");
	if (ReynoldStresses.size() != size_t(nCell))
		throw ValueError("HydroForceEngine.turbulentFluctuation: ReynoldStresses has " + std::to_string(ReynoldStresses.size()) + " values; it needs nCell = " +
		                 std::to_string(nCell) + " (fluidResolution computes them).");
	if (!(dtFluct > 0)) throw ValueError("HydroForceEngine.turbulentFluctuation: dtFluct (the period at which the model is called) must be positive.");
	const size_t nb = scene->bodies->size();
	for (auto* v : { &vFluctX, &vFluctY, &vFluctZ, &fluctTime })
		if (v->size() < nb) v->resize(nb, 0);
	if (fluctLayer.size() < nb) fluctLayer.resize(nb, -1);
	std::normal_distribution<double> normal(0., 1.);
	for (const int id : ids) {
		const Body* b = (*scene->bodies)[id].get();
		if (!sphereOf(b)) continue;
		const Real z     = b->state->pos[2];
		const int  layer = int(math::floor((z - zRef) / deltaZ));
		if (z < bedElevation || layer < 0 || layer >= nCell) {
			vFluctX[id] = vFluctY[id] = vFluctZ[id] = 0, fluctTime[id] = 0, fluctLayer[id] = -1;
			continue;
		}
		fluctTime[id] -= dtFluct;
		if (fluctTime[id] > 0 && !(zDependent && fluctLayer[id] != layer)) continue;
		// a new eddy: velocities of variance |R|/rho, the streamwise one against the shear (so that <u'x u'z> = -R/rho),
		// living one turnover time eta_t/|R| (1/|du/dz|) of its layer
		const Real R = ReynoldStresses[layer], sigma = math::sqrt(math::abs(R) / densFluid);
		const Real x1 = Real(normal(rng)), x2 = Real(normal(rng)), x3 = Real(normal(rng));
		vFluctZ[id]   = sigma * x1;
		vFluctX[id]   = unCorrelatedFluctuations ? sigma * x2 : -math::sign(R) * sigma * x1;
		vFluctY[id]   = sigma * x3;
		const Real et = turbulentViscosity.size() == size_t(nCell) ? turbulentViscosity[layer] : Real(0);
		fluctTime[id] = math::abs(R) > 0 && et > 0 ? et / math::abs(R) : dtFluct;
		fluctLayer[id] = layer;
	}
}

void HydroForceEngine::turbulentFluctuation() { fluctuate(false); }
void HydroForceEngine::turbulentFluctuationZDep() { fluctuate(true); }

}  // namespace yade
