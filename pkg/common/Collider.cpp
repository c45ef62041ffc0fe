#include "pkg/common/Collider.hpp"
#include "lib/base/Threads.hpp"
#include "pkg/common/Shapes.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>

namespace yade {

YADE_ABSTRACT(Collider)
YADE_PLUGIN(InsertionSortCollider)

bool Collider::mayCollide(const Membership& b1, const Membership& b2) const {
	if (!(b1.groupMask & b2.groupMask)) return false;
	if (b1.clumpMember && b2.clumpMember && b1.clumpId == b2.clumpId) return false;
	if (avoidSelfInteractionMask && b1.groupMask == b2.groupMask && (b1.groupMask & avoidSelfInteractionMask)) return false;
	return true;
}

bool InsertionSortCollider::isActivated() {
	if (doSort || lastBodyCount != long(scene->bodies->size()) || scene->interactions->collidersMustRun || shapeEditsAtRun != Shape::edits.load())
		return true;
	const auto&             bodies = scene->bodies->body;
	const long              nb     = long(bodies.size());
	const SphereKinematics& K      = scene->kinematics;
	if (refsStamp != SphereKinematics::edits.load() || refsScene != scene || refs.size() != size_t(nb) || !K.current(size_t(nb)))
		return checkObjects();
	// No sphere in the arrays can have left its sweep sphere while the approach (twice the sum of the largest motion
	// of a sphere in each step, SphereKinematics::approach) has grown, since the check that read every position, by
	// less than twice the smallest margin a sphere had left then: only the other bodies are looked at
	if (sweepBound && K.approachRestarts == restartsAtCheck && K.approach >= approachAtCheck &&
	    (K.approach - approachAtCheck) * 0.5 < minSphereMargin * (1 - 1e-9)) {
		setFunctorsScene();
		for (const int i : nonSpheres) {
			const SweepRef& r = refs[i];
			if (!((bodies[i]->state->pos - r.refPos).squaredNorm() <= r.s2)) return true;
			if (turnedOut(*bodies[i])) return true;
		}
		return false;
	}
	// the positions of spheres from the scene's arrays (current: see SphereKinematics), of other bodies from their state
	bool run = false;
	setFunctorsScene();
#pragma omp parallel for schedule(static) reduction(|| : run) if (nb > 5000)
	for (long i = 0; i < nb; i++) {
		const SweepRef& r = refs[i];
		if (r.s2 < 0) continue;
		const bool      sphere = K.pr[i].rad >= 0;
		const Vector3r& x      = sphere ? K.pr[i].pos : bodies[i]->state->pos;
		if (!((x - r.refPos).squaredNorm() <= r.s2)) run = true;  // (NaN compares false: a run)
		else if (!sphere && turnedOut(*bodies[i])) run = true;
	}
	return run;
}

void InsertionSortCollider::setFunctorsScene() {
	for (auto& f : boundDispatcher->functors)
		if (f) f->scene = scene;
}

// A body that is not a sphere can leave its bound without its centre moving, by turning (a box or a facet rotated
// about itself): while it turns, its extent (the functor's box without sweep) is checked to lie in its bound still.
bool InsertionSortCollider::turnedOut(const Body& b, bool evenAtRest) {
	if (!b.shape || !b.bound || !b.state || (!evenAtRest && b.state->angVel == Vector3r::Zero())) return false;
	const DispatchEntry& e = boundDispatcher->resolve1(b.shape->classInfo());
	if (!e.f) return false;
	thread_local std::shared_ptr<Bound> tight;  // (scratch, one per thread)
	static_cast<BoundFunctor*>(e.f)->go(*b.shape, tight, *b.state, 0);
	if (!tight) return false;
	// (NaN compares false: out)
	return !((tight->min.array() >= b.bound->min.array()).all() && (tight->max.array() <= b.bound->max.array()).all());
}

bool InsertionSortCollider::checkObjects() {
	const unsigned long stamp  = SphereKinematics::edits.load();  // (before reading the objects)
	const auto&         bodies = scene->bodies->body;
	const long          nb     = long(bodies.size());
	const Real          nan    = std::numeric_limits<Real>::quiet_NaN();
	bool                run    = false;
	refs.resize(nb);
	setFunctorsScene();
	// (in parallel for many bodies: this runs every step when the arrays are stale)
#pragma omp parallel for schedule(static) reduction(|| : run) if (nb > 5000)
	for (long i = 0; i < nb; i++) {
		const Body* b = bodies[i].get();
		SweepRef&   r = refs[i];
		r.s2          = -1;
		if (!b || !b->shape) continue;
		if (!b->isBounded()) {
			if (b->bound) run = true, r.s2 = nan;
			continue;
		}
		if (!b->bound) {
			run = true, r.s2 = nan;
			continue;
		}
		const Real s = b->bound->sweepLength;
		r.refPos     = b->bound->refPos;
		r.s2         = s * s;
		// NaN (never bounded) compares false and triggers a run as well
		if (!((b->state->pos - r.refPos).squaredNorm() <= r.s2)) run = true;
		else if (&b->shape->classInfo() != &Sphere::staticClassInfo() && turnedOut(*b, true)) run = true;  // (turned since, e.g. from Python)
	}
	refsStamp = stamp, refsScene = scene;
	// The shortcut's baseline (isActivated), from the positions just read, when the arrays are current: from here on
	// NewtonIntegrator adds every motion of a sphere in them to the approach, and anything else that changes a body
	// makes them stale (then this check runs again first)
	const SphereKinematics& K = scene->kinematics;
	sweepBound                = !run && K.current(size_t(nb));
	if (sweepBound) {
		approachAtCheck = K.approach, restartsAtCheck = K.approachRestarts;
		minSphereMargin = std::numeric_limits<Real>::infinity();
		nonSpheres.clear();
		for (long i = 0; i < nb; i++) {
			const SweepRef& r = refs[i];
			if (r.s2 < 0) continue;
			if (K.pr[i].rad >= 0) minSphereMargin = std::min(minSphereMargin, math::sqrt(r.s2) - (bodies[i]->state->pos - r.refPos).norm());
			else nonSpheres.push_back(int(i));
		}
	}
	return run;
}

void InsertionSortCollider::action() {
	Scene&     sc        = *scene;
	const bool forceSort = doSort;
	doSort               = false;
	sc.interactions->collidersMustRun = false;
	shapeEditsAtRun                   = Shape::edits.load();  // (before reading the shapes)
	if (lastBodyCount < 0) numReinit++;
	// the Verlet distance: negative means relative to the smallest sphere radius
	if (verletDist < 0) {
		Real minR = std::numeric_limits<Real>::infinity();
		for (auto& b : *sc.bodies)
			if (b && b->shape)
				if (auto* s = dynamic_cast<const Sphere*>(b->shape.get())) minR = std::min(minR, s->radius);
		effectiveVerletDist = math::isfinite(static_cast<double>(minR)) ? -verletDist * minR : Real(0);
	} else
		effectiveVerletDist = verletDist;
	boundDispatcher->scene     = scene;
	boundDispatcher->sweepDist = effectiveVerletDist;
	boundDispatcher->action();  // all bounds, enlarged by the Verlet distance

	detectPairs();  // (only pairs that may collide)
	auto&      ic   = *sc.interactions;
	const long iter = sc.iter;
	// pairs already in the container are marked as seen (in parallel: each pair is its own interaction); the others
	// become new potential interactions, inserted in the order of `pairs` (as a serial loop would)
	const long np = long(pairs.size());
	const int  nt = (np > 20000 && !omp_in_parallel()) ? omp_get_max_threads() : 1;
	emptyLists(missing, nt);
#pragma omp parallel num_threads(nt) if (nt > 1)
	{
		const auto [lo, hi] = threadPart(np);
		for (long k = lo; k < hi; k++) {
			if (Interaction* I = ic.findRaw(pairs[k].first, pairs[k].second)) I->iterLastSeen = iter;
			else missing[omp_get_thread_num()].push_back(k);
		}
	}
	size_t inserted = 0;
	for (auto& m : missing)
		for (long k : m) {
			inserted++;
			auto n          = std::make_shared<Interaction>(pairs[k].first, pairs[k].second);
			n->iterLastSeen = iter;
			n->iterBorn     = iter;
			ic.insert(n);
		}
	auto& bs = *sc.bodies;
	// potential interactions whose bounds do not overlap any more are gone (the others keep their order)
	ic.eraseIf([iter](const Interaction& I) { return !I.isReal() && I.iterLastSeen < iter; });
	// the interactions in space order (by the grid cell of their bodies), when enough of them are out of it: the
	// InteractionLoop's threads then take parts of space, and each walks its contacts with their bodies' data near
	ic.orderBy(bodyKey, keySlack, forceSort || inserted * 4 > ic.size());  // (a new table: all of it)
	lastBodyCount = long(bs.size());
	lastRunIter   = iter;
	numAction++;
	refsStamp = ~0ul;  // (the bounds moved: isActivated reads them again)
	sweepBound = false;
}

void InsertionSortCollider::detectPairs() {
	pairs.clear();
	auto& bs = scene->bodies->body;
	small.clear(), big.clear(), ext.clear();
	bodyKey.assign(bs.size(), InteractionContainer::noKey);
	keySlack = 0;
	for (size_t i = 0; i < bs.size(); i++) {
		const auto& b = bs[i];
		if (!b || !b->bound || !b->isBounded()) continue;
		const Box      x { b->bound->min, b->bound->max, int(i), Membership(*b) };
		const Vector3r d = x.max - x.min;
		if (!d.allFinite()) {
			big.push_back(x);
			continue;
		}
		small.push_back(x);
		ext.push_back(d.maxCoeff());
	}
	// bodies much larger than the typical one (facets of a box, walls) are checked against all others
	if (!ext.empty()) {
		sortedExt.assign(ext.begin(), ext.end());
		std::nth_element(sortedExt.begin(), sortedExt.begin() + sortedExt.size() / 2, sortedExt.end());
		const Real limit = 4 * sortedExt[sortedExt.size() / 2];
		keep.clear(), keepExt.clear();
		for (size_t k = 0; k < small.size(); k++) {
			if (ext[k] > limit) big.push_back(small[k]);
			else keep.push_back(small[k]), keepExt.push_back(ext[k]);
		}
		small.swap(keep);
		ext.swap(keepExt);
	}
	auto overlap = [](const Box& a, const Box& b) {
		return a.min[0] <= b.max[0] && b.min[0] <= a.max[0] && a.min[1] <= b.max[1] && b.min[1] <= a.max[1] && a.min[2] <= b.max[2] &&
		       b.min[2] <= a.max[2];
	};
	auto may = [this](const Box& a, const Box& b) { return mayCollide(a.m, b.m); };
	if (!small.empty()) {
		Real     h  = *std::max_element(ext.begin(), ext.end());
		Vector3r lo = Vector3r::Constant(std::numeric_limits<Real>::infinity()), hi = -lo;
		for (const Box& x : small) {
			lo = lo.cwiseMin(x.min);
			hi = hi.cwiseMax(x.min);
		}
		if (!(h > 0)) h = std::max(Real(1e-12), (hi - lo).maxCoeff());
		// keep the grid no larger than a few cells per body (sparse scenes get coarser cells)
		Vector3i dims;
		for (int pass = 0; pass < 60; pass++) {
			for (int a = 0; a < 3; a++)
				dims[a] = int(math::floor(static_cast<double>((hi[a] - lo[a]) / h))) + 1;
			double cells = double(dims[0]) * dims[1] * dims[2];
			if (cells <= 4.0 * small.size() + 64) break;
			h *= Real(std::max(1.26, math::cbrt(cells / (4.0 * small.size() + 64))));
		}
		const size_t nCells = size_t(dims[0]) * dims[1] * dims[2];
		auto         cellOf = [&](const Vector3r& p, int a) { return std::min(dims[a] - 1, std::max(0, int(math::floor(static_cast<double>((p[a] - lo[a]) / h))))); };
		cellStart.assign(nCells + 1, 0);
		bodyCell.resize(small.size());
		for (size_t k = 0; k < small.size(); k++) {
			const Vector3r& m = small[k].min;
			size_t          c = (size_t(cellOf(m, 2)) * dims[1] + cellOf(m, 1)) * dims[0] + cellOf(m, 0);
			bodyCell[k]       = int(c);
			cellStart[c + 1]++;
		}
		for (size_t c = 0; c < nCells; c++)
			cellStart[c + 1] += cellStart[c];
		cellBodies.resize(small.size());  // (indices into small)
		cellFill.assign(cellStart.begin(), cellStart.end() - 1);
		for (size_t k = 0; k < small.size(); k++) {
			cellBodies[cellFill[bodyCell[k]]++] = int(k);
			bodyKey[small[k].id]                = bodyCell[k];
		}
		keySlack = 2 * dims[0] * dims[1];
		// in parallel over contiguous ranges of the bodies in cell order (the neighbours' boxes are then near in
		// memory, and the pairs come out in space order), the pairs of each range in its own list, joined in order
		// (the order of a serial loop)
		const long ns = long(small.size());
		const int  nt = (ns > 5000 && !omp_in_parallel()) ? omp_get_max_threads() : 1;
		emptyLists(part, nt);
#pragma omp parallel num_threads(nt) if (nt > 1)
		{
			const auto [lo, hi] = threadPart(ns);
			auto&      out      = part[omp_get_thread_num()];
			for (long q0 = lo; q0 < hi; q0++) {
				const int  k  = cellBodies[q0];
				const Box& a  = small[k];
				const int  c  = bodyCell[k];
				const int  cx = c % dims[0], cy = (c / dims[0]) % dims[1], cz = c / (dims[0] * dims[1]);
				for (int z = std::max(0, cz - 1); z <= std::min(dims[2] - 1, cz + 1); z++)
					for (int y = std::max(0, cy - 1); y <= std::min(dims[1] - 1, cy + 1); y++)
						for (int x = std::max(0, cx - 1); x <= std::min(dims[0] - 1, cx + 1); x++) {
							const size_t cc = (size_t(z) * dims[1] + y) * dims[0] + x;
							for (int q = cellStart[cc]; q < cellStart[cc + 1]; q++) {
								const Box& b = small[cellBodies[q]];
								if (b.id > a.id && overlap(a, b) && may(a, b)) out.emplace_back(a.id, b.id);
							}
						}
			}
		}
		for (auto& v : part)
			pairs.insert(pairs.end(), v.begin(), v.end());
	}
	for (size_t a = 0; a < big.size(); a++) {
		const Box& x = big[a];
		for (const Box& y : small)
			if (overlap(x, y) && may(x, y)) pairs.emplace_back(std::min(x.id, y.id), std::max(x.id, y.id));
		for (size_t b = a + 1; b < big.size(); b++)
			if (overlap(x, big[b]) && may(x, big[b])) pairs.emplace_back(std::min(x.id, big[b].id), std::max(x.id, big[b].id));
	}
}

}  // namespace yade
