#include "pkg/common/Clump.hpp"
#include "pkg/common/Shapes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>
#include <unordered_set>

namespace yade {

YADE_PLUGIN(Clump)

namespace clumps {

namespace {
	std::string bodyName(Body::id_t id) { return "#" + std::to_string(id); }
	const Sphere* sphereOf(const Body& b) { return b.shape && &b.shape->classInfo() == &Sphere::staticClassInfo() ? static_cast<const Sphere*>(b.shape.get()) : nullptr; }
	Clump&        shapeOf(Body& b) { return static_cast<Clump&>(*b.shape); }
	// a member's volume: a sphere's, else its mass over its material's density (0 without one)
	Real memberVolume(const Body& b) {
		if (const Sphere* s = sphereOf(b)) return Real(4) / 3 * math::pi * math::pow3(s->radius);
		if (b.material && b.material->density > 0) return b.state->mass / b.material->density;
		return 0;
	}
	// the inertia tensor of a body in global axes (its State.inertia is in its local, principal axes)
	Matrix3r globalInertia(const State& s) {
		const Matrix3r R = s.ori.toRotationMatrix();
		return R * s.inertia.asDiagonal() * R.transpose();
	}
	// |q|² E - q qᵀ: the parallel-axis term of a unit point mass at q
	Matrix3r parallelAxis(const Vector3r& q) { return q.squaredNorm() * Matrix3r::Identity() - q * q.transpose(); }
	// erases one body and its interactions (as the body container's erase from Python always did)
	void eraseOne(Scene& s, Body::id_t id) {
		for (auto& I : s.interactions->withBody(id))
			s.interactions->erase(I->id1, I->id2);
		s.bodies->body[id]->clumpId = Body::ID_NONE;
		s.bodies->erase(id);
	}
	// the interactions between members of one clump go (there are none between them from now on)
	void eraseInnerInteractions(Scene& s, const std::vector<Body::id_t>& members) {
		const std::unordered_set<Body::id_t> in(members.begin(), members.end());
		for (Body::id_t m : members)
			for (auto& I : s.interactions->withBody(m))
				if (in.count(I->id1) && in.count(I->id2)) s.interactions->erase(I->id1, I->id2);
	}
	// Rigid motion (v at the clump's centroid, ω) to the members' velocities; positions are not moved
	void membersFollow(Scene& s, const Body& cb) {
		const Clump& c  = static_cast<const Clump&>(*cb.shape);
		const State& cs = *cb.state;
		for (Body::id_t m : c.memberIds) {
			State& ms = *s.bodies->body[m]->state;
			ms.vel    = cs.vel + cs.angVel.cross(ms.pos - cs.pos);
			ms.angVel = cs.angVel;
			ms.angMom = ms.ori * ms.inertia.cwiseProduct(ms.ori.conjugate() * ms.angVel);
		}
	}
	Body::id_t checkedId(Scene& s, long id, const char* where) {
		if (id < 0 || size_t(id) >= s.bodies->size() || !s.bodies->body[id])
			throw IndexError(std::string(where) + ": there is no body " + bodyName(Body::id_t(id)) + ".");
		return Body::id_t(id);
	}
	// A spherical cap of a sphere of radius R (density 1) beyond the plane at distance a from its centre, along its
	// axis: volume, first moment, inertia about the axis and about a transverse axis through the sphere's centre (the
	// integrals of π(R²-z²), π z(R²-z²), π(R²-z²)²/2 and π[(R²-z²)²/4 + z²(R²-z²)] from a to R)
	struct Cap {
		Real V, Fz, Iax, Iperp;
	};
	Cap cap(Real R, Real a) {
		const Real R2 = R * R;
		auto       v  = [&](Real z) { return R2 * z - z * z * z / 3; };
		auto       f  = [&](Real z) { return R2 * z * z / 2 - math::pow2(z * z) / 4; };
		auto       q  = [&](Real z) { return R2 * R2 * z - 2 * R2 * z * z * z / 3 + math::pow2(z * z) * z / 5; };
		auto       p  = [&](Real z) { return R2 * z * z * z / 3 - math::pow2(z * z) * z / 5; };
		return { math::pi * (v(R) - v(a)), math::pi * (f(R) - f(a)), math::pi / 2 * (q(R) - q(a)), math::pi / 4 * (q(R) - q(a)) + math::pi * (p(R) - p(a)) };
	}
	// subtracts from the sums about x0 (mass M, first moment F, second moment S, own inertias J, volume) a cap of the
	// sphere at c (radius R) cut at distance a along the unit axis n
	void capSubtract(const Vector3r& c, Real R, Real a, const Vector3r& n, Real rho, const Vector3r& x0, Real& M, Vector3r& F, Matrix3r& S, Matrix3r& J, Real& vol) {
		const Cap k = cap(R, a);
		if (!(k.V > 0)) return;
		const Real     m = rho * k.V;
		const Vector3r g = c + n * (k.Fz / k.V);                                                               // its centroid
		const Matrix3r Ic = rho * (k.Iax * n * n.transpose() + k.Iperp * (Matrix3r::Identity() - n * n.transpose()));  // about c
		const Vector3r q = g - x0;
		M -= m, F -= m * q, S -= m * q * q.transpose(), J -= Ic - m * parallelAxis(g - c), vol -= k.V;
	}
	// the lens (intersection) of two spheres: a cap of each beyond their radical plane, or the smaller one whole
	void lensSubtract(const Vector3r& c1, Real r1, const Vector3r& c2, Real r2, Real rho, const Vector3r& x0, Real& M, Vector3r& F, Matrix3r& S, Matrix3r& J,
	                  Real& vol) {
		const Real d = (c2 - c1).norm();
		if (d >= r1 + r2) return;
		if (d <= math::abs(r1 - r2)) {
			const bool     first = r1 <= r2;
			const Vector3r c     = first ? c1 : c2;
			capSubtract(c, first ? r1 : r2, -(first ? r1 : r2), Vector3r::UnitX(), rho, x0, M, F, S, J, vol);
			return;
		}
		const Vector3r n  = (c2 - c1) / d;
		const Real     a1 = (d * d + r1 * r1 - r2 * r2) / (2 * d), a2 = d - a1;
		capSubtract(c1, r1, a1, n, rho, x0, M, F, S, J, vol);
		capSubtract(c2, r2, a2, -n, rho, x0, M, F, S, J, vol);
	}
}  // namespace

void changed() {
	SphereKinematics::bump();
	Interaction::edits++;
	Shape::edits++;  // (the collider runs at its next step: members' pairs may be allowed or forbidden now)
}

Real lensVolume(Real r1, Real r2, Real d) {
	if (d >= r1 + r2) return 0;
	if (d <= math::abs(r1 - r2)) return Real(4) / 3 * math::pi * math::pow3(std::min(r1, r2));
	return math::pi * math::pow2(r1 + r2 - d) * (d * d + 2 * d * (r1 + r2) - 3 * math::pow2(r1 - r2)) / (12 * d);
}

void checkGrid(const std::vector<const Body*>& members, int discretization) {
	Vector3r lo = Vector3r::Constant(std::numeric_limits<Real>::infinity()), hi = -lo;
	bool     any = false;
	for (const Body* b : members) {
		if (!b->state->pos.allFinite()) throw ValueError("clump: body #" + std::to_string(b->id) + " is at a position that is not finite.");
		if (const Sphere* s = sphereOf(*b)) {
			lo = lo.cwiseMin(b->state->pos - Vector3r::Constant(s->radius)), hi = hi.cwiseMax(b->state->pos + Vector3r::Constant(s->radius));
			any = true;
		}
	}
	if (discretization <= 0 || !any) return;
	const Vector3r L = hi - lo;
	double         cells = 1;
	for (int a = 0; a < 3; a++)
		cells *= std::max(1., std::ceil(static_cast<double>(L[a] / L.minCoeff() * discretization) - 1e-9));
	if (!(cells <= maxGridCells))
		throw ValueError("clump: discretization=" + std::to_string(discretization) + " makes " + std::to_string(cells) + " grid cells (at most " +
		                 std::to_string(long(maxGridCells)) + ").");
}

MassProps massProps(const std::vector<const Body*>& members, int discretization) {
	MassProps P;
	if (members.empty()) return P;
	std::vector<const Body*> spheres, others;
	for (const Body* b : members)
		(discretization > 0 && sphereOf(*b) ? spheres : others).push_back(b);
	// the sums about a reference point x0 (the first member) first: mass M, first moment F, second moment S (Σ m q qᵀ),
	// own inertias J (global axes); then the centroid c = x0 + F/M and I_c = J + tr(S) E - S - M (|e|² E - e eᵀ), e = F/M
	const Vector3r x0 = members[0]->state->pos;
	Real           M  = 0;
	Vector3r       F  = Vector3r::Zero();
	Matrix3r       S  = Matrix3r::Zero(), J = Matrix3r::Zero();
	for (const Body* b : others) {
		const State&   st = *b->state;
		const Vector3r q  = st.pos - x0;
		M += st.mass, F += st.mass * q, S += st.mass * q * q.transpose(), J += globalInertia(st);
		P.volume += memberVolume(*b);
	}
	if (!spheres.empty()) {
		// the grid: cells of size h = L_min/discretization over the spheres' bounding box, a cell in the clump when its
		// centre is in a sphere, with that sphere's density (mass over volume; the first such sphere: overlaps once)
		Vector3r lo = Vector3r::Constant(std::numeric_limits<Real>::infinity()), hi = -lo;
		for (const Body* b : spheres) {
			const Real r = sphereOf(*b)->radius;
			lo           = lo.cwiseMin(b->state->pos - Vector3r::Constant(r));
			hi           = hi.cwiseMax(b->state->pos + Vector3r::Constant(r));
		}
		const Vector3r L = hi - lo;
		const Real     h = L.minCoeff() / discretization;
		checkGrid(members, discretization);
		Vector3i n;
		for (int a = 0; a < 3; a++)
			n[a] = std::max(1, int(std::ceil(static_cast<double>(L[a] / h) - 1e-9)));
		const double      cells = double(n[0]) * n[1] * n[2];
		std::vector<char> taken(size_t(cells), 0);
		const Real        dV = h * h * h, cellOwn = h * h / 6;  // (a cube's inertia per unit mass about its centre: h²/6)
		Real              sumOwn = 0;
		for (const Body* b : spheres) {
			const Real     r = sphereOf(*b)->radius, V = Real(4) / 3 * math::pi * math::pow3(r), rho = V > 0 ? b->state->mass / V : Real(0);
			const Vector3r x = b->state->pos;
			Vector3i       k0, k1;
			for (int a = 0; a < 3; a++) {
				k0[a] = std::max(0, int(math::floor(static_cast<double>((x[a] - r - lo[a]) / h))));
				k1[a] = std::min(n[a] - 1, int(math::floor(static_cast<double>((x[a] + r - lo[a]) / h))));
			}
			for (int k = k0[2]; k <= k1[2]; k++)
				for (int j = k0[1]; j <= k1[1]; j++)
					for (int i = k0[0]; i <= k1[0]; i++) {
						const size_t   ix = (size_t(k) * n[1] + j) * n[0] + i;
						const Vector3r p  = lo + h * Vector3r(i + Real(0.5), j + Real(0.5), k + Real(0.5));
						if (taken[ix] || (p - x).squaredNorm() > r * r) continue;
						taken[ix]       = 1;
						const Real     dm = rho * dV;
						const Vector3r q  = p - x0;
						M += dm, F += dm * q, S += dm * q * q.transpose(), sumOwn += dm * cellOwn;
						P.volume += dV;
					}
		}
		J += sumOwn * Matrix3r::Identity();
		// (a grid so coarse that no cell's centre is in a sphere: the sum instead, not a clump without mass)
		if (std::find(taken.begin(), taken.end(), char(1)) == taken.end()) return massProps(members, 0);
	}
	if (discretization < 0) {
		// the pair overlaps (lenses) of sphere members subtracted (replaceByClumps): each lens with the density of the
		// later member of the pair, as the grid counts an overlap once with the earlier member's density
		for (size_t j = 0; j < others.size(); j++)
			for (size_t i = 0; i < j; i++) {
				const Sphere *si = sphereOf(*others[i]), *sj = sphereOf(*others[j]);
				if (!si || !sj) continue;
				const State &a = *others[i]->state, &b = *others[j]->state;
				const Real   Vj = Real(4) / 3 * math::pi * math::pow3(sj->radius), rho = Vj > 0 ? b.mass / Vj : Real(0);
				lensSubtract(a.pos, si->radius, b.pos, sj->radius, rho, x0, M, F, S, J, P.volume);
			}
	}
	P.mass = M;
	if (M > 0) {
		const Vector3r e = F / M;
		P.centroid       = x0 + e;
		P.inertia        = J + (S.trace() * Matrix3r::Identity() - S) - M * parallelAxis(e);
	} else {
		Vector3r c = Vector3r::Zero();
		for (const Body* b : members)
			c += b->state->pos;
		P.centroid = c / Real(members.size());
		P.inertia  = J;
	}
	if (discretization == 0 && M > 0) {
		// (the documented sum about the centroid directly: Σ m_i d_i² + I_i)
		Matrix3r I = Matrix3r::Zero();
		for (const Body* b : members)
			I += globalInertia(*b->state) + b->state->mass * parallelAxis(b->state->pos - P.centroid);
		P.inertia = I;
	}
	P.inertia = (P.inertia + P.inertia.transpose()) * Real(0.5);
	return P;
}

Body& clumpBody(Scene& s, Body::id_t id, const char* where) {
	if (id < 0 || size_t(id) >= s.bodies->size() || !s.bodies->body[id])
		throw IndexError(std::string(where) + ": there is no body " + bodyName(id) + ".");
	Body& b = *s.bodies->body[id];
	if (!b.isClump()) throw ValueError(std::string(where) + ": body " + bodyName(id) + " is not a clump.");
	return b;
}

void updateProperties(Scene& s, Body& cb, int discretization, bool keepMotion) {
	Clump&                   c = shapeOf(cb);
	std::vector<const Body*> members;
	for (Body::id_t m : c.memberIds)
		members.push_back(s.bodies->body[m].get());
	const MassProps P  = massProps(members, discretization);
	State&          cs = *cb.state;
	// principal axes: the clump's orientation takes the eigenvectors (a right-handed basis), its inertia the moments
	Eigen::SelfAdjointEigenSolver<Matrix3r> es(P.inertia);
	Matrix3r                                R = es.eigenvectors();
	Vector3r                                I = es.eigenvalues().cwiseMax(Real(0));
	if (es.info() != Eigen::Success || !R.allFinite()) R = Matrix3r::Identity(), I = P.inertia.diagonal();
	if (R.determinant() < 0) R.col(2) = -R.col(2);
	const Quaternionr q = Quaternionr(R).normalized();
	// the motion: kept as a rigid motion (v at the new centroid), or the members' momenta
	Vector3r v, w;
	if (keepMotion) {
		w = cs.angVel;
		v = cs.vel + w.cross(P.centroid - cs.pos);
	} else {
		Real     m = 0;
		Vector3r p = Vector3r::Zero();
		for (const Body* b : members)
			m += b->state->mass, p += b->state->mass * b->state->vel;
		v          = m > 0 ? Vector3r(p / m) : Vector3r::Zero();
		Vector3r L = Vector3r::Zero();  // about the centroid, relative to v
		for (const Body* b : members) {
			const State& ms = *b->state;
			L += ms.mass * (ms.pos - P.centroid).cross(ms.vel - v) + globalInertia(ms) * ms.angVel;
		}
		Vector3r lLoc = q.conjugate() * L;
		for (int k = 0; k < 3; k++)
			lLoc[k] = I[k] > 0 ? lLoc[k] / I[k] : Real(0);
		w = q * lLoc;
	}
	cs.mass    = P.mass;
	cs.pos     = P.centroid;
	cs.ori     = q;
	cs.inertia = I;
	cs.vel     = v;
	cs.angVel  = w;
	cs.angMom  = q * I.cwiseProduct(q.conjugate() * w);
	c.relPos.resize(members.size());
	c.relOri.resize(4 * members.size());
	for (size_t k = 0; k < members.size(); k++) {
		const State& ms = *members[k]->state;
		c.relPos[k]     = q.conjugate() * (ms.pos - P.centroid);
		Quaternionr r   = q.conjugate() * ms.ori;
		c.relOri[4 * k] = r.w(), c.relOri[4 * k + 1] = r.x(), c.relOri[4 * k + 2] = r.y(), c.relOri[4 * k + 3] = r.z();
	}
	c.volume         = P.volume;
	c.discretization = discretization;
	c.ids            = c.memberIds;
	membersFollow(s, cb);
	changed();
}

Body::id_t make(Scene& s, const std::vector<Body::id_t>& ids, int discretization) {
	if (ids.empty()) throw ValueError("clump: the list of bodies is empty.");
	std::unordered_set<Body::id_t> seen;
	for (Body::id_t id : ids) {
		checkedId(s, id, "clump");
		const Body& b = *s.bodies->body[id];
		if (b.isClump()) throw ValueError("clump: body " + bodyName(id) + " is a clump (a standalone body is expected).");
		if (b.isClumpMember()) throw ValueError("clump: body " + bodyName(id) + " is already a member of clump " + bodyName(b.clumpId) + ".");
		if (!seen.insert(id).second) throw ValueError("clump: body " + bodyName(id) + " is twice in the list.");
	}
	std::vector<const Body*> mb;
	for (Body::id_t id : ids)
		mb.push_back(s.bodies->body[id].get());
	checkGrid(mb, discretization);
	const Body& first = *s.bodies->body[ids[0]];
	auto        cb    = std::make_shared<Body>();
	auto        shape = std::make_shared<Clump>();
	shape->memberIds.assign(ids.begin(), ids.end());
	cb->shape    = shape;
	cb->material = first.material;
	cb->state    = std::make_shared<State>();
	cb->groupMask = first.groupMask;
	cb->setBounded(false);
	cb->setAspherical(true);
	bool anyDynamic = false;
	for (Body::id_t id : ids)
		anyDynamic = anyDynamic || s.bodies->body[id]->isDynamic();
	if (!anyDynamic) cb->state->blockedDOFs = State::DOF_ALL;
	const Body::id_t cid = s.bodies->insert(cb, s.iter, s.time);
	cb->clumpId          = cid;
	for (Body::id_t id : ids)
		s.bodies->body[id]->clumpId = cid;
	eraseInnerInteractions(s, ids);
	updateProperties(s, *cb, discretization, false);
	cb->state->refPos = cb->state->pos;
	cb->state->refOri = cb->state->ori;
	return cid;
}

bool erase(Scene& s, Body::id_t id, bool eraseMembers) {
	if (!s.bodies->exists(id)) return false;
	Body& b = *s.bodies->body[id];
	if (b.isClump()) {
		const std::vector<int> members = shapeOf(b).memberIds;
		for (Body::id_t m : members)
			if (s.bodies->exists(m)) {
				if (eraseMembers) eraseOne(s, m);
				else s.bodies->body[m]->clumpId = Body::ID_NONE;
			}
		eraseOne(s, id);
		changed();
		return true;
	}
	if (b.isClumpMember()) {
		const Body::id_t cid = b.clumpId;
		eraseOne(s, id);
		if (s.bodies->exists(cid) && s.bodies->body[cid]->isClump()) {
			Body&  cb = *s.bodies->body[cid];
			Clump& c  = shapeOf(cb);
			auto   it = std::find(c.memberIds.begin(), c.memberIds.end(), id);
			if (it != c.memberIds.end()) {
				const size_t k = size_t(it - c.memberIds.begin());
				c.memberIds.erase(it);
				c.relPos.erase(c.relPos.begin() + k);
				c.relOri.erase(c.relOri.begin() + 4 * k, c.relOri.begin() + 4 * k + 4);
			}
			c.ids = c.memberIds;
			if (c.memberIds.empty()) eraseOne(s, cid);
			else updateProperties(s, cb, c.discretization, true);
		}
		changed();
		return true;
	}
	eraseOne(s, id);
	return true;
}

void addTo(Scene& s, const std::vector<Body::id_t>& bodies, Body::id_t cid, int discretization) {
	Body& cb = clumpBody(s, cid, "addToClump");
	if (bodies.empty()) throw ValueError("addToClump: the list of bodies is empty.");
	// what joins: standalone bodies, and every member of another clump given by itself or by one of its members
	std::vector<Body::id_t> join, absorbed;
	std::unordered_set<Body::id_t> seen;
	for (Body::id_t id : bodies) {
		checkedId(s, id, "addToClump");
		const Body& b = *s.bodies->body[id];
		if (id == cid) throw ValueError("addToClump: body " + bodyName(id) + " is the clump itself.");
		if (b.isClumpMember() && b.clumpId == cid) throw ValueError("addToClump: body " + bodyName(id) + " is already a member of clump " + bodyName(cid) + ".");
		const Body::id_t d = b.isClump() ? id : (b.isClumpMember() ? b.clumpId : Body::ID_NONE);
		if (d != Body::ID_NONE) {
			if (!s.bodies->exists(d) || !s.bodies->body[d]->isClump()) throw ValueError("addToClump: body " + bodyName(id) + " names clump " + bodyName(d) + ", which is not there.");
			if (std::find(absorbed.begin(), absorbed.end(), d) != absorbed.end()) continue;
			absorbed.push_back(d);
			for (Body::id_t m : shapeOf(*s.bodies->body[d]).memberIds)
				if (seen.insert(m).second) join.push_back(m);
		} else if (seen.insert(id).second)
			join.push_back(id);
		else
			throw ValueError("addToClump: body " + bodyName(id) + " is twice in the list.");
	}
	{
		std::vector<const Body*> mb;
		for (Body::id_t m : shapeOf(cb).memberIds)
			mb.push_back(s.bodies->body[m].get());
		for (Body::id_t m : join)
			mb.push_back(s.bodies->body[m].get());
		checkGrid(mb, discretization);
	}
	for (Body::id_t d : absorbed) {
		for (Body::id_t m : shapeOf(*s.bodies->body[d]).memberIds)
			s.bodies->body[m]->clumpId = Body::ID_NONE;
		eraseOne(s, d);
	}
	Clump& c = shapeOf(cb);
	for (Body::id_t m : join) {
		s.bodies->body[m]->clumpId = cid;
		c.memberIds.push_back(m);
	}
	eraseInnerInteractions(s, c.memberIds);
	updateProperties(s, cb, discretization, true);
}

bool release(Scene& s, Body::id_t bid, Body::id_t cid, int discretization) {
	Body& cb = clumpBody(s, cid, "releaseFromClump");
	checkedId(s, bid, "releaseFromClump");
	Body& b = *s.bodies->body[bid];
	if (!(b.isClumpMember() && b.clumpId == cid)) throw ValueError("releaseFromClump: body " + bodyName(bid) + " is not a member of clump " + bodyName(cid) + ".");
	Clump& c = shapeOf(cb);
	if (c.memberIds.size() <= 2) return false;
	std::vector<const Body*> mb;
	for (Body::id_t m : c.memberIds)
		if (m != bid) mb.push_back(s.bodies->body[m].get());
	checkGrid(mb, discretization);
	const size_t k = size_t(std::find(c.memberIds.begin(), c.memberIds.end(), bid) - c.memberIds.begin());
	c.memberIds.erase(c.memberIds.begin() + k);
	b.clumpId = Body::ID_NONE;  // (it keeps the velocity of the clump's motion at its place)
	updateProperties(s, cb, discretization, true);
	return true;
}

std::vector<std::pair<Body::id_t, std::vector<Body::id_t>>> replaceByClumps(Scene& s, const std::vector<Template>& templates, const std::vector<Real>& amounts,
                                                                            int discretization) {
	if (templates.size() != amounts.size())
		throw ValueError("replaceByClumps: " + std::to_string(templates.size()) + " templates but " + std::to_string(amounts.size()) + " amounts (one each).");
	Real sum = 0;
	for (size_t k = 0; k < amounts.size(); k++) {
		if (!(amounts[k] >= 0 && amounts[k] <= 1)) throw ValueError("replaceByClumps: amount " + std::to_string(k) + " is not between 0 and 1.");
		sum += amounts[k];
	}
	if (sum > 1 + 1e-9) throw ValueError("replaceByClumps: the amounts add up to more than 1.");
	// each template's volume (pair overlaps subtracted, as documented) at scale 1
	std::vector<Real> tVol;
	for (size_t k = 0; k < templates.size(); k++) {
		const Template& t = templates[k];
		if (t.radii.size() != t.pos.size() || t.radii.empty()) throw ValueError("replaceByClumps: template " + std::to_string(k) + " needs as many radii as positions (at least one).");
		Real V = 0;
		for (size_t i = 0; i < t.radii.size(); i++) {
			if (!(t.radii[i] > 0)) throw ValueError("replaceByClumps: template " + std::to_string(k) + " has a radius that is not positive.");
			V += Real(4) / 3 * math::pi * math::pow3(t.radii[i]);
			for (size_t j = 0; j < i; j++)
				V -= lensVolume(t.radii[i], t.radii[j], (t.pos[i] - t.pos[j]).norm());
		}
		if (!(V > 0)) throw ValueError("replaceByClumps: template " + std::to_string(k) + " has no volume.");
		tVol.push_back(V);
	}
	// the standalone spheres, in a pseudo-random order (the same in every run): the first ones take the first template
	std::vector<Body::id_t> spheres;
	for (auto& b : *s.bodies)
		if (b && b->isStandalone() && sphereOf(*b)) spheres.push_back(b->id);
	std::mt19937 rng(5489u);
	std::shuffle(spheres.begin(), spheres.end(), rng);
	std::uniform_real_distribution<double> uni(0, 1);
	std::vector<std::pair<Body::id_t, std::vector<Body::id_t>>> ret;
	size_t next = 0;
	for (size_t k = 0; k < templates.size(); k++) {
		const Template& t = templates[k];
		size_t          n = size_t(std::llround(static_cast<double>(amounts[k]) * double(spheres.size())));
		n                 = std::min(n, spheres.size() - next);
		for (size_t q = 0; q < n; q++, next++) {
			const std::shared_ptr<Body> old = s.bodies->body[spheres[next]];
			const Real                  R = sphereOf(*old)->radius, Vs = Real(4) / 3 * math::pi * math::pow3(R);
			const Real                  scale = math::cbrt(Vs / tVol[k]);
			const Real                  rho   = Vs > 0 ? old->state->mass / Vs : Real(0);
			// a random orientation, uniform over the rotations (Shoemake)
			const double      u1 = uni(rng), u2 = uni(rng), u3 = uni(rng);
			const Quaternionr rot(Real(std::sqrt(1 - u1) * std::sin(2 * M_PI * u2)), Real(std::sqrt(1 - u1) * std::cos(2 * M_PI * u2)),
			                      Real(std::sqrt(u1) * std::sin(2 * M_PI * u3)), Real(std::sqrt(u1) * std::cos(2 * M_PI * u3)));
			std::vector<std::shared_ptr<Body>> made;
			for (size_t i = 0; i < t.radii.size(); i++) {
				auto       b = std::make_shared<Body>();
				const Real r = scale * t.radii[i], V = Real(4) / 3 * math::pi * math::pow3(r);
				auto       sh = std::make_shared<Sphere>(r);
				sh->color = old->shape->color, sh->wire = old->shape->wire, sh->highlight = old->shape->highlight;
				b->shape     = sh;
				b->material  = old->material;
				b->state     = old->material ? old->material->newAssocState() : std::make_shared<State>();
				b->state->pos = b->state->refPos = old->state->pos + rot * (scale * t.pos[i]);
				b->state->mass        = rho * V;
				b->state->inertia     = Vector3r::Constant(Real(2) / 5 * rho * V * r * r);
				b->state->blockedDOFs = old->state->blockedDOFs;
				b->state->isDamped    = old->state->isDamped;
				b->state->vel         = old->state->vel;
				b->groupMask          = old->groupMask;
				b->flags              = old->flags & ~Body::FLAG_ASPHERICAL;
				made.push_back(b);
			}
			eraseOne(s, old->id);
			std::vector<Body::id_t> ids;
			for (auto& b : made)
				ids.push_back(s.bodies->insert(b, s.iter, s.time));
			const Body::id_t cid = make(s, ids, discretization > 0 ? discretization : -1);  // (-1: pair overlaps subtracted)
			ret.emplace_back(cid, ids);
		}
	}
	return ret;
}

Real roundness(Scene& s, const std::vector<Body::id_t>& exclude) {
	const std::unordered_set<Body::id_t> ex(exclude.begin(), exclude.end());
	Real                                 sum = 0;
	long                                 n   = 0;
	for (auto& b : *s.bodies) {
		if (!b || ex.count(b->id)) continue;
		if (b->isClump()) {
			// RC = R1/R2: the radius of the sphere of the clump's volume over the radius of the sphere about its
			// centroid that holds every member sphere
			const Clump& c  = shapeOf(*b);
			Real         R2 = 0;
			for (Body::id_t m : c.memberIds) {
				const Body& mb = *s.bodies->body[m];
				const Sphere* sp = sphereOf(mb);
				R2             = std::max(R2, (mb.state->pos - b->state->pos).norm() + (sp ? sp->radius : Real(0)));
			}
			const Real R1 = math::cbrt(3 * c.volume / (4 * math::pi));
			if (R2 > 0) sum += R1 / R2, n++;
		} else if (b->isStandalone() && sphereOf(*b))
			sum += 1, n++;
	}
	if (!n) throw ValueError("getRoundness: there is no clump or standalone sphere to measure (all excluded, or none in the scene).");
	return sum / n;
}

void grow(Scene& s, Body& cb, Real m, bool updateMass) {
	if (!(m > 0) || !math::isfinite(m)) throw ValueError("growParticles: the multiplier must be positive and finite.");
	Clump&       c  = shapeOf(cb);
	State&       cs = *cb.state;
	const Real   m3 = m * m * m, m5 = m3 * m * m;
	for (size_t k = 0; k < c.memberIds.size(); k++) {
		Body& b = *s.bodies->body[c.memberIds[k]];
		if (b.shape && &b.shape->classInfo() == &Sphere::staticClassInfo()) static_cast<Sphere&>(*b.shape).radius *= m;
		b.state->pos = cs.pos + m * (b.state->pos - cs.pos);
		if (updateMass) b.state->mass *= m3, b.state->inertia *= m5;
		c.relPos[k] *= m;
	}
	c.volume *= m3;
	if (updateMass) {
		cs.mass *= m3, cs.inertia *= m5;
		cs.angMom = cs.ori * cs.inertia.cwiseProduct(cs.ori.conjugate() * cs.angVel);
	}
	membersFollow(s, cb);
	changed();
}

void updateAll(Scene& s, const std::vector<Body::id_t>& exclude, int discretization) {
	const std::unordered_set<Body::id_t> ex(exclude.begin(), exclude.end());
	for (auto& b : *s.bodies)
		if (b && b->isClump() && !ex.count(b->id)) {
			std::vector<const Body*> mb;
			for (Body::id_t m : shapeOf(*b).memberIds)
				mb.push_back(s.bodies->body[m].get());
			checkGrid(mb, discretization);
		}
	for (auto& b : *s.bodies)
		if (b && b->isClump() && !ex.count(b->id)) updateProperties(s, *b, discretization, true);
}

}  // namespace clumps
}  // namespace yade
