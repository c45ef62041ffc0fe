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
	// (a periodic scene: a run when the periodicity changed, or when the cell's change since the last run and the
	// bodies' motions together may have brought pairs in touch)
	if (periodic != scene->isPeriodic) return true;
	const Real cm = periodic ? cellMargin() : Real(0);
	if (!(cm >= 0)) return true;
	const auto&             bodies = scene->bodies->body;
	const long              nb     = long(bodies.size());
	const SphereKinematics& K      = scene->kinematics;
	if (refsStamp != SphereKinematics::edits.load() || refsScene != scene || refs.size() != size_t(nb) || !K.current(size_t(nb)))
		return checkObjects(cm);
	if (cm > 0) {
		// (the same as below, each body's margin less cm)
		if (sweepBound && K.approachRestarts == restartsAtCheck && K.approach >= approachAtCheck &&
		    (K.approach - approachAtCheck) * 0.5 + cm < minSphereMargin * (1 - 1e-9)) {
			for (const int i : nonSpheres) {
				const SweepRef& r = refs[i];
				if (!((bodies[i]->state->pos - r.refPos).norm() + cm <= math::sqrt(r.s2))) return true;
			}
			return false;
		}
		for (long i = 0; i < nb; i++) {
			const SweepRef& r = refs[i];
			if (r.s2 < 0) continue;
			const Vector3r& x = K.pr[i].rad >= 0 ? K.pr[i].pos : bodies[i]->state->pos;
			if (!((x - r.refPos).norm() + cm <= math::sqrt(r.s2))) return true;
		}
		return false;
	}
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

bool InsertionSortCollider::checkObjects(Real cellMargin) {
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
		else if (cellMargin > 0 && !((b->state->pos - r.refPos).norm() + cellMargin <= s)) run = true;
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

	periodic = sc.isPeriodic && sc.cell;
	if (periodic) detectPairsPeri();  // (and their cellDist in pairCells)
	else detectPairs();               // (only pairs that may collide)
	auto&      ic   = *sc.interactions;
	const long iter = sc.iter;
	// (a potential interaction found across the cell by another image than before: its new cellDist, and what the
	// contact loop knew of it forgotten)
	std::atomic<bool> cellsChanged { false };
	// pairs already in the container are marked as seen (in parallel: each pair is its own interaction); the others
	// become new potential interactions, inserted in the order of `pairs` (as a serial loop would)
	const long np = long(pairs.size());
	const int  nt = (np > 20000 && !omp_in_parallel()) ? omp_get_max_threads() : 1;
	emptyLists(missing, nt);
#pragma omp parallel num_threads(nt) if (nt > 1)
	{
		const auto [lo, hi] = threadPart(np);
		for (long k = lo; k < hi; k++) {
			if (Interaction* I = ic.findRaw(pairs[k].first, pairs[k].second)) {
				I->iterLastSeen = iter;
				if (periodic && I->cellDist != pairCells[k] && !I->isReal()) {
					I->cellDist = pairCells[k];
					ic.hot[I->linIx].setKind(0);
					cellsChanged = true;
				}
			} else missing[omp_get_thread_num()].push_back(k);
		}
	}
	size_t inserted = 0;
	for (auto& m : missing)
		for (long k : m) {
			inserted++;
			auto n          = std::make_shared<Interaction>(pairs[k].first, pairs[k].second);
			n->iterLastSeen = iter;
			n->iterBorn     = iter;
			if (periodic) n->cellDist = pairCells[k];
			ic.insert(n);
		}
	auto& bs = *sc.bodies;
	// potential interactions whose bounds do not overlap any more are gone (the others keep their order)
	ic.eraseIf([iter](const Interaction& I) { return !I.isReal() && I.iterLastSeen < iter; });
	// the interactions in space order (by the grid cell of their bodies), when enough of them are out of it: the
	// InteractionLoop's threads then take parts of space, and each walks its contacts with their bodies' data near
	if (!ic.orderBy(bodyKey, keySlack, forceSort || inserted * 4 > ic.size()) && cellsChanged) ic.layout++;  // (a new table: all of it)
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

Real InsertionSortCollider::cellMargin() const {
	const Cell* c = scene->cell.get();
	if (!c) return std::numeric_limits<Real>::quiet_NaN();
	// an interaction's image moved by (hSize - hSizeAtRun)·cellDist since the run, |cellDist_j| <= cellSpan_j
	Real d = 0;
	for (int j = 0; j < 3; j++)
		d += (c->hSize.col(j) - hSizeAtRun.col(j)).norm() * cellSpan[j];
	return d / 2;
}

// The periodic cell (§2.1.6): the bounds are boxes in the cell's unsheared coordinates (the Bo1 functors make them so in
// a sheared cell), where the cell is the box [0, size) and an image of a body is its box shifted by whole sizes. Each box
// is wrapped into the cell by its lower corner (its period kept), and two boxes touch where one overlaps the other
// shifted by m cells, m in {-1, 0, 1} along each axis (no body spans half the cell: at most one m per axis); the pair's
// cellDist is then m + k1 - k2 (k their periods: the second body's image shifted by hSize·cellDist is near the first).
// Bodies larger than that (allowBiggerThanPeriod) stay where they are and are tested against every other body with the
// image nearest to them. The pairs are found with a grid over the cell, periodic as the cell.
void InsertionSortCollider::detectPairsPeri() {
	const Cell&    cell = *scene->cell;
	const Vector3r S    = cell.size;
	auto&          bs   = scene->bodies->body;
	pairs.clear(), pairCells.clear();
	periSmall.clear(), periMid.clear(), periBig.clear(), ext.clear();
	bodyKey.assign(bs.size(), InteractionContainer::noKey);
	keySlack = 0;
	Vector3i kmin = Vector3i::Zero(), kmax = Vector3i::Zero();
	for (size_t i = 0; i < bs.size(); i++) {
		const auto& b = bs[i];
		if (!b || !b->bound || !b->isBounded()) continue;
		PeriBox        x { b->bound->min, b->bound->max, Vector3i::Zero(), int(i), Membership(*b) };
		const Vector3r d = x.max - x.min;
		bool           big = false;
		for (int a = 0; a < 3; a++)
			if (!(d[a] < S[a] / 2)) big = true;  // (NaN and infinite too)
		if (big) {
			if (!allowBiggerThanPeriod) {
				int a = 0;
				for (int k = 0; k < 3; k++)
					if (!(d[k] < S[k] / 2)) a = k;
				throw std::runtime_error("InsertionSortCollider: body #" + std::to_string(i) + " spans " + std::to_string(static_cast<double>(d[a])) +
				                         " along axis " + std::to_string(a) + " of the periodic cell, whose size there is " + std::to_string(static_cast<double>(S[a])) +
				                         " (a body may span less than half of the cell: enlarge the cell, or set InsertionSortCollider.allowBiggerThanPeriod=True for a floor or walls that stay in the cell's first period).");
			}
			periBig.push_back(x);
			continue;
		}
		for (int a = 0; a < 3; a++) {
			x.min[a] = Cell::wrapNum(x.min[a], S[a], x.period[a]);
			x.max[a] -= Real(x.period[a]) * S[a];
		}
		kmin = kmin.cwiseMin(x.period), kmax = kmax.cwiseMax(x.period);
		periSmall.push_back(x);
		ext.push_back(d.maxCoeff());
	}
	for (int a = 0; a < 3; a++)
		cellSpan[a] = Real(1 + kmax[a] - kmin[a]);
	hSizeAtRun = cell.hSize;
	// bodies much larger than the typical one (facets) are tested against all others, as in the aperiodic search
	if (!ext.empty()) {
		sortedExt.assign(ext.begin(), ext.end());
		std::nth_element(sortedExt.begin(), sortedExt.begin() + sortedExt.size() / 2, sortedExt.end());
		const Real limit = 4 * sortedExt[sortedExt.size() / 2];
		periKeep.clear(), keepExt.clear();
		for (size_t k = 0; k < periSmall.size(); k++) {
			if (ext[k] > limit) periMid.push_back(periSmall[k]);
			else periKeep.push_back(periSmall[k]), keepExt.push_back(ext[k]);
		}
		periSmall.swap(periKeep);
		ext.swap(keepExt);
	}
	const Real tol = overlapTolerance;
	// along axis a: the m in {-1, 0, 1} for which x overlaps y shifted by m cells
	auto axisShift = [&S, tol](const PeriBox& x, const PeriBox& y, int a, int& m) {
		const Real t = tol * S[a];
		for (int k = -1; k <= 1; k++) {
			const Real sh = Real(k) * S[a];
			if (x.min[a] - t <= y.max[a] + sh && y.min[a] + sh <= x.max[a] + t) return m = k, true;
		}
		return false;
	};
	// the pair of two wrapped boxes (ids in order) and its cellDist, if they touch and may collide
	auto wrapped = [&](const PeriBox& x, const PeriBox& y, std::vector<std::pair<int, int>>& out, std::vector<Vector3i>& outC) {
		Vector3i m;
		for (int a = 0; a < 3; a++)
			if (!axisShift(x, y, a, m[a])) return;
		if (!mayCollide(x.m, y.m)) return;
		if (x.id < y.id) out.emplace_back(x.id, y.id), outC.push_back(m + x.period - y.period);
		else out.emplace_back(y.id, x.id), outC.push_back(-m + y.period - x.period);
	};
	// a big body (not wrapped) and another: per axis, the images of y overlapping x; of several (x spans more than
	// half the cell there), the one nearest x's centre (x infinite along the axis: y itself)
	auto withBig = [&](const PeriBox& x, const PeriBox& y) {
		Vector3i m;
		for (int a = 0; a < 3; a++) {
			const Real t = tol * S[a];
			if (!math::isfinite(x.min[a]) || !math::isfinite(x.max[a])) {
				if (!(x.min[a] <= y.max[a] + t && y.min[a] <= x.max[a] + t)) return;  // (infinite on one side only)
				m[a] = y.period[a];  // (any image touches: y itself, cellDist 0 along this axis)
				continue;
			}
			const Real lo = -math::floor(-(x.min[a] - t - y.max[a]) / S[a]), hi = math::floor((x.max[a] + t - y.min[a]) / S[a]);
			if (!(lo <= hi) || !(math::abs(lo) < 1e9) || !(math::abs(hi) < 1e9)) return;
			const Real want = math::floor(((x.min[a] + x.max[a]) - (y.min[a] + y.max[a])) / (2 * S[a]) + Real(0.5));
			m[a]            = int(std::min(hi, std::max(lo, want)));
		}
		if (!mayCollide(x.m, y.m)) return;
		// (x's period is zero: y's image shifted by m cells from its wrapped place, i.e. m - y.period from where it is)
		if (x.id < y.id) pairs.emplace_back(x.id, y.id), pairCells.push_back(m - y.period);
		else pairs.emplace_back(y.id, x.id), pairCells.push_back(y.period - m);
	};
	if (!periSmall.empty()) {
		// a grid of dims cells over the box [0, S): cells at least as wide as the largest box, wrapping around
		const Real h = std::max(*std::max_element(ext.begin(), ext.end()), Real(1e-300));
		Vector3i   dims;
		Vector3r   width;
		for (int pass = 0;; pass++) {
			for (int a = 0; a < 3; a++) {
				dims[a]  = std::max(1, std::min(1 << 20, int(math::floor(static_cast<double>(S[a] / (h * (1 << std::min(pass, 20))))))));
				width[a] = S[a] / dims[a];
			}
			const double cells = double(dims[0]) * dims[1] * dims[2];
			if (cells <= 4.0 * periSmall.size() + 64 || pass > 60) break;
		}
		const size_t nCells = size_t(dims[0]) * dims[1] * dims[2];
		auto         cellOf = [&](const Vector3r& p, int a) { return std::min(dims[a] - 1, std::max(0, int(math::floor(static_cast<double>(p[a] / width[a]))))); };
		cellStart.assign(nCells + 1, 0);
		bodyCell.resize(periSmall.size());
		for (size_t k = 0; k < periSmall.size(); k++) {
			const Vector3r& m = periSmall[k].min;
			const size_t    c = (size_t(cellOf(m, 2)) * dims[1] + cellOf(m, 1)) * dims[0] + cellOf(m, 0);
			bodyCell[k]       = int(c);
			cellStart[c + 1]++;
		}
		for (size_t c = 0; c < nCells; c++)
			cellStart[c + 1] += cellStart[c];
		cellBodies.resize(periSmall.size());
		cellFill.assign(cellStart.begin(), cellStart.end() - 1);
		for (size_t k = 0; k < periSmall.size(); k++) {
			cellBodies[cellFill[bodyCell[k]]++] = int(k);
			bodyKey[periSmall[k].id]            = bodyCell[k];
		}
		keySlack = 2 * dims[0] * dims[1];
		// the neighbours of a cell along each axis: -1, 0, +1 around the cell (distinct: fewer than 3 cells wrap onto
		// the same ones)
		int nOff[3], off[3][3];
		for (int a = 0; a < 3; a++) {
			nOff[a] = std::min(3, dims[a]);
			for (int k = 0; k < nOff[a]; k++)
				off[a][k] = dims[a] == 2 ? k : k - 1;  // (two cells: the cell and the other one)
			if (dims[a] == 1) off[a][0] = 0;
		}
		const long ns = long(periSmall.size());
		const int  nt = (ns > 5000 && !omp_in_parallel()) ? omp_get_max_threads() : 1;
		emptyLists(part, nt);
		emptyLists(partCells, nt);
		auto& partC = partCells;
#pragma omp parallel num_threads(nt) if (nt > 1)
		{
			const auto [lo, hi] = threadPart(ns);
			auto&      out      = part[omp_get_thread_num()];
			auto&      outC     = partC[omp_get_thread_num()];
			for (long q0 = lo; q0 < hi; q0++) {
				const int      k  = cellBodies[q0];
				const PeriBox& x  = periSmall[k];
				const int      c  = bodyCell[k];
				const int      cx = c % dims[0], cy = (c / dims[0]) % dims[1], cz = c / (dims[0] * dims[1]);
				for (int iz = 0; iz < nOff[2]; iz++)
					for (int iy = 0; iy < nOff[1]; iy++)
						for (int ix = 0; ix < nOff[0]; ix++) {
							const int    z = (cz + off[2][iz] + dims[2]) % dims[2], y = (cy + off[1][iy] + dims[1]) % dims[1], w = (cx + off[0][ix] + dims[0]) % dims[0];
							const size_t cc = (size_t(z) * dims[1] + y) * dims[0] + w;
							for (int q = cellStart[cc]; q < cellStart[cc + 1]; q++) {
								const PeriBox& y2 = periSmall[cellBodies[q]];
								if (y2.id > x.id) wrapped(x, y2, out, outC);
							}
						}
			}
		}
		for (int t = 0; t < nt; t++)
			pairs.insert(pairs.end(), part[t].begin(), part[t].end()), pairCells.insert(pairCells.end(), partC[t].begin(), partC[t].end());
	}
	for (size_t a = 0; a < periMid.size(); a++) {
		for (const PeriBox& y : periSmall)
			wrapped(periMid[a], y, pairs, pairCells);
		for (size_t b = a + 1; b < periMid.size(); b++)
			wrapped(periMid[a], periMid[b], pairs, pairCells);
	}
	for (size_t a = 0; a < periBig.size(); a++) {
		const PeriBox& x = periBig[a];
		for (const PeriBox& y : periSmall)
			withBig(x, y);
		for (const PeriBox& y : periMid)
			withBig(x, y);
		for (size_t b = a + 1; b < periBig.size(); b++) {
			const PeriBox& y = periBig[b];
			if (x.min[0] <= y.max[0] && y.min[0] <= x.max[0] && x.min[1] <= y.max[1] && y.min[1] <= x.max[1] && x.min[2] <= y.max[2] && y.min[2] <= x.max[2] &&
			    mayCollide(x.m, y.m))
				pairs.emplace_back(std::min(x.id, y.id), std::max(x.id, y.id)), pairCells.push_back(Vector3i::Zero());
		}
	}
}

}  // namespace yade
