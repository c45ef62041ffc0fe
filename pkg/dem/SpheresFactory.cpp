#include "pkg/dem/SpheresFactory.hpp"
#include "pkg/common/Shapes.hpp"

#include <iostream>
#include <random>
#include <sstream>

namespace yade {

YADE_PLUGIN(SpheresFactory)
YADE_PLUGIN(BoxFactory)
YADE_PLUGIN(CircularFactory)

namespace {
	std::string num(Real v) {
		std::ostringstream o;
		o << static_cast<double>(v);
		return o.str();
	}
	bool finite3(const Vector3r& v) { return math::isfinite(v[0]) && math::isfinite(v[1]) && math::isfinite(v[2]); }

	// the point of the triangle abc nearest to p
	Vector3r closestOnTriangle(const Vector3r& p, const Vector3r& a, const Vector3r& b, const Vector3r& c) {
		const Vector3r ab = b - a, ac = c - a, ap = p - a;
		const Real     d1 = ab.dot(ap), d2 = ac.dot(ap);
		if (d1 <= 0 && d2 <= 0) return a;
		const Vector3r bp = p - b;
		const Real     d3 = ab.dot(bp), d4 = ac.dot(bp);
		if (d3 >= 0 && d4 <= d3) return b;
		const Real vc = d1 * d4 - d3 * d2;
		if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
		const Vector3r cp = p - c;
		const Real     d5 = ab.dot(cp), d6 = ac.dot(cp);
		if (d6 >= 0 && d5 <= d6) return c;
		const Real vb = d5 * d2 - d1 * d6;
		if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
		const Real va = d3 * d6 - d5 * d4;
		if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
		const Real den = 1 / (va + vb + vc);
		return a + ab * (vb * den) + ac * (vc * den);
	}

	// whether a sphere (p, r) would overlap the body: exactly for spheres, facets, walls and boxes, by the bound for
	// other shapes
	bool overlaps(const Body& b, const Vector3r& p, Real r) {
		const State& s = *b.state;
		if (auto* sph = dynamic_cast<const Sphere*>(b.shape.get())) return (p - s.pos).squaredNorm() < math::pow2(r + sph->radius);
		if (auto* f = dynamic_cast<const Facet*>(b.shape.get())) {
			const Matrix3r R = s.ori.toRotationMatrix();
			const Vector3r q = closestOnTriangle(p, s.pos + R * f->vertices[0], s.pos + R * f->vertices[1], s.pos + R * f->vertices[2]);
			return (p - q).squaredNorm() < r * r;
		}
		if (auto* w = dynamic_cast<const Wall*>(b.shape.get())) return math::abs(p[w->axis] - s.pos[w->axis]) < r;
		if (auto* bx = dynamic_cast<const Box*>(b.shape.get())) {
			const Vector3r l = s.ori.conjugate() * (p - s.pos);
			return (l - l.cwiseMax(-bx->extents).cwiseMin(bx->extents)).squaredNorm() < r * r;
		}
		if (!b.bound) return false;
		for (int k = 0; k < 3; k++)
			if (p[k] + r < b.bound->min[k] || p[k] - r > b.bound->max[k]) return false;
		return true;
	}
}

Real SpheresFactory::random01() {
	if (rngSeed == 0) {
		std::random_device rd;
		rngSeed = (static_cast<long long>(rd()) << 31) ^ rd() ^ 1;
	}
	uint64_t z = uint64_t(rngSeed) + 0x9E3779B97F4A7C15ull * uint64_t(++rngCount);
	z          = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
	z          = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
	z ^= z >> 31;
	return Real(double(z >> 11) * 0x1.0p-53);
}

void SpheresFactory::checkRegion() const {
	throw std::runtime_error(getClassName() + " has no region: the spheres' positions come from a derived engine, BoxFactory or CircularFactory.");
}
Vector3r SpheresFactory::pickRandomPosition(Real) {
	checkRegion();
	return Vector3r::Zero();
}
void SpheresFactory::regionBox(Vector3r& lo, Vector3r& hi) const {
	checkRegion();
	lo = hi = Vector3r::Zero();
}

void BoxFactory::checkRegion() const {
	if (!finite3(center)) throw ValueError("BoxFactory.center must be given (a finite Vector3).");
	if (!finite3(extents) || extents.minCoeff() < 0) throw ValueError("BoxFactory.extents must be given (half-sizes of the region, not negative).");
}
void BoxFactory::regionBox(Vector3r& lo, Vector3r& hi) const { lo = center - extents, hi = center + extents; }
Vector3r BoxFactory::pickRandomPosition(Real r) {
	// (the sphere inside the region where it is wider than the sphere; in a flat direction, on its plane)
	Vector3r p;
	for (int k = 0; k < 3; k++)
		p[k] = center[k] + (2 * random01() - 1) * std::max(Real(0), extents[k] - r);
	return p;
}

void CircularFactory::checkRegion() const {
	if (!finite3(center)) throw ValueError("CircularFactory.center must be given (a finite Vector3).");
	if (!(radius > 0) || !math::isfinite(radius)) throw ValueError("CircularFactory.radius must be positive, not " + num(radius) + ".");
	if (!(length >= 0) || !math::isfinite(length)) throw ValueError("CircularFactory.length must not be negative, not " + num(length) + ".");
	if (!finite3(normal) || !(normal.norm() > 0)) throw ValueError("CircularFactory.normal must be given (the axis of the disk or cylinder, a non-zero Vector3).");
}
void CircularFactory::regionBox(Vector3r& lo, Vector3r& hi) const {
	const Vector3r n = normal.normalized();
	Vector3r       h;
	for (int k = 0; k < 3; k++)
		h[k] = radius * math::sqrt(std::max(Real(0), 1 - n[k] * n[k])) + length / 2 * math::abs(n[k]);
	lo = center - h, hi = center + h;
}
Vector3r CircularFactory::pickRandomPosition(Real r) {
	const Vector3r n = normal.normalized();
	// two unit vectors perpendicular to the axis
	Vector3r e1 = n.cross(math::abs(n[0]) < Real(0.9) ? Vector3r::UnitX() : Vector3r::UnitY()).normalized();
	Vector3r e2 = n.cross(e1);
	const Real rho = std::max(Real(0), radius - r) * math::sqrt(random01()), phi = 2 * math::pi * random01();
	const Real h   = (2 * random01() - 1) * std::max(Real(0), length / 2 - r);
	return center + rho * (math::cos(phi) * e1 + math::sin(phi) * e2) + h * n;
}

Real SpheresFactory::pickRadius(int& cls) {
	cls = -1;
	if (PSDsizes.empty()) return rMin + random01() * (rMax - rMin);
	// the class furthest behind its share of the distribution (number or mass produced / share)
	const size_t n = PSDcum.size();
	PSDdone.resize(n, Real(0));
	const Real total = PSDcum.back();
	Real       best  = math::maxReal();
	for (size_t i = 0; i < n; i++) {
		const Real share = (PSDcum[i] - (i ? PSDcum[i - 1] : Real(0))) / total;
		if (!(share > 0)) continue;
		const Real behind = PSDdone[i] / share;
		if (behind < best) best = behind, cls = int(i);
	}
	const Real d = exactDiam ? PSDsizes[cls] : PSDsizes[cls] + random01() * (PSDsizes[cls + 1] - PSDsizes[cls]);
	return d / 2;
}

void SpheresFactory::action() {
	const std::string cls = getClassName();
	if (!(massFlowRate >= 0)) throw ValueError(cls + ".massFlowRate must be given (kg/s, not negative), not " + num(massFlowRate) + ".");
	checkRegion();
	if (PSDsizes.empty() && PSDcum.empty()) {
		if (math::isnan(rMin)) rMin = rMax;
		if (math::isnan(rMax)) rMax = rMin;
		if (!(rMin > 0) || !(rMax >= rMin) || !math::isfinite(rMax))
			throw ValueError(cls + ": the radii rMin (" + num(rMin) + ") and rMax (" + num(rMax) + ") must be positive with rMin <= rMax (or give PSDsizes and PSDcum).");
	} else {
		const size_t want = PSDcum.size() + (exactDiam ? 0 : 1);
		if (PSDcum.empty() || PSDsizes.size() != want)
			throw ValueError(cls + ": PSDsizes has " + std::to_string(PSDsizes.size()) + " diameters and PSDcum " + std::to_string(PSDcum.size()) +
			                 " values; with exactDiam=" + (exactDiam ? "True" : "False") + " they must number " + (exactDiam ? "the same" : "one more diameter than values") + ".");
		for (size_t i = 0; i < PSDsizes.size(); i++)
			if (!(PSDsizes[i] > 0) || !math::isfinite(PSDsizes[i]) || (!exactDiam && i && !(PSDsizes[i] >= PSDsizes[i - 1])))
				throw ValueError(cls + ".PSDsizes must be positive diameters" + std::string(exactDiam ? "" : " in ascending order") + " (item " + std::to_string(i) + " is " + num(PSDsizes[i]) + ").");
		for (size_t i = 0; i < PSDcum.size(); i++)
			if (!(PSDcum[i] >= (i ? PSDcum[i - 1] : Real(0))) || !math::isfinite(PSDcum[i]))
				throw ValueError(cls + ".PSDcum must be cumulative: not negative, not decreasing (item " + std::to_string(i) + " is " + num(PSDcum[i]) + ").");
		if (!(PSDcum.back() > 0)) throw ValueError(cls + ".PSDcum must end with a positive value.");
	}
	auto& mats = scene->materials;
	if (mats.empty()) throw ValueError(cls + ": O.materials is empty; the new spheres take the shared material materialId.");
	const long mid = materialId < 0 ? long(mats.size()) + materialId : long(materialId);
	if (mid < 0 || size_t(mid) >= mats.size())
		throw IndexError(cls + ".materialId=" + std::to_string(materialId) + ": there are " + std::to_string(mats.size()) + " shared materials.");
	const std::shared_ptr<Material>& mat = mats[mid];
	const unsigned                   dofs = State::dofFromString(blockedDOFs);
	// the velocity's direction and norms
	Real vLo = vMin, vHi = vMax;
	if (math::isnan(vLo)) vLo = math::isnan(vHi) ? Real(0) : vHi;
	if (math::isnan(vHi)) vHi = vLo;
	Vector3r dir = finite3(normalVel) ? normalVel : normal;
	if (vHi != 0 && (!finite3(dir) || !(dir.norm() > 0)))
		throw ValueError(cls + ": the spheres' velocity needs a direction: normalVel or normal (a non-zero Vector3).");
	if (vHi != 0) dir.normalize();
	const Real angle = math::isnan(vAngle) ? Real(0) : vAngle;

	goalMass += massFlowRate * scene->dt;
	auto&                    bodies = *scene->bodies;
	std::vector<const Body*> near;  // the bodies a new sphere may overlap (found once per step, when one is made)
	bool                     nearFound = false;
	while (totalMass < goalMass) {
		if (maxParticles >= 0 && numParticles >= maxParticles) break;
		if (maxMass >= 0 && totalMass >= maxMass) break;
		int        psdClass;
		const Real r = pickRadius(psdClass);
		if (!nearFound) {
			// every body whose bound meets the region's box, grown by the largest diameter
			Vector3r lo, hi;
			regionBox(lo, hi);
			const Real reach = PSDsizes.empty() ? 2 * rMax : *std::max_element(PSDsizes.begin(), PSDsizes.end());
			lo -= Vector3r::Constant(reach), hi += Vector3r::Constant(reach);
			for (const auto& b : bodies) {
				if (!b || !b->shape || b->isClump()) continue;
				if (b->bound) {
					bool apart = false;
					for (int k = 0; k < 3; k++)
						if (b->bound->max[k] < lo[k] || b->bound->min[k] > hi[k]) apart = true;
					if (apart && !dynamic_cast<const Wall*>(b->shape.get())) continue;
				}
				near.push_back(b.get());
			}
			nearFound = true;
		}
		Vector3r p;
		bool     placed = false;
		for (int attempt = 0; attempt < maxAttempt && !placed; attempt++) {
			p      = pickRandomPosition(r);
			placed = true;
			for (const Body* b : near)
				if (overlaps(*b, p, r)) {
					placed = false;
					break;
				}
		}
		if (!placed) {
			if (!silent)
				std::cerr << cls << ": no place found for a sphere of radius " << static_cast<double>(r) << " after " << maxAttempt << " attempts"
				          << (stopIfFailed ? "; the factory stops (massFlowRate=0)." : "; trying again at the next step.") << std::endl;
			if (stopIfFailed || silent) massFlowRate = 0, goalMass = totalMass;  // (stopped: no more attempts)
			break;
		}
		auto b      = std::make_shared<Body>();
		auto sh     = std::make_shared<Sphere>(r);
		sh->color   = color.minCoeff() >= 0 ? color : Vector3r(random01(), random01(), random01());
		b->shape    = sh;
		b->material = mat;
		b->state    = mat->newAssocState();
		State& s    = *b->state;
		const Real V = Real(4) / 3 * math::pi * r * r * r;
		s.mass       = V * mat->density;
		s.inertia    = Vector3r::Constant(Real(2) / 5 * s.mass * r * r);
		s.pos = s.refPos = p;
		if (vHi != 0) {
			// a direction within the cone of half-angle vAngle about dir, uniform on the sphere's cap
			const Real     cosT = 1 - random01() * (1 - math::cos(angle)), sinT = math::sqrt(std::max(Real(0), 1 - cosT * cosT));
			const Real     phi  = 2 * math::pi * random01();
			const Vector3r e1   = dir.cross(math::abs(dir[0]) < Real(0.9) ? Vector3r::UnitX() : Vector3r::UnitY()).normalized();
			const Vector3r e2   = dir.cross(e1);
			s.vel               = (vLo + random01() * (vHi - vLo)) * (cosT * dir + sinT * (math::cos(phi) * e1 + math::sin(phi) * e2));
		}
		s.blockedDOFs = dofs;
		b->groupMask  = mask;
		const Body::id_t id = bodies.insert(b, scene->iter, scene->time);
		near.push_back(b.get());
		ids.push_back(id);
		numParticles++;
		totalMass += s.mass;
		totalVolume += V;
		if (psdClass >= 0) PSDdone[psdClass] += PSDcalculateMass ? s.mass : Real(1);
	}
}

}  // namespace yade
