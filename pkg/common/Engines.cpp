#include "pkg/common/Engines.hpp"
#include "pkg/common/Shapes.hpp"

#include <chrono>
#include <exception>
#include <iostream>
#include <omp.h>

namespace yade {

YADE_PLUGIN(ForceResetter)
YADE_ABSTRACT(FieldApplier)
YADE_PLUGIN(GravityEngine)
YADE_PLUGIN(PeriodicEngine)
YADE_PLUGIN(InteractionLoop)

void ForceResetter::action() {
	scene->forces.resize(scene->bodies->size());
	scene->forces.reset(false);
	if (scene->trackEnergy) scene->energy->resetResettables();
}

void GravityEngine::action() {
	if (warnOnce) {
		std::cerr << "GravityEngine is deprecated, consider using NewtonIntegrator.gravity instead (unless you need energy tracking or selective gravity application using groupMask)." << std::endl;
		warnOnce = false;
	}
	const Real dt = scene->dt;
	scene->forces.resize(scene->bodies->size());
	Real work = 0;
	for (auto& b : *scene->bodies) {
		if (!b || b->isClumpMember() || (mask != 0 && !b->maskCompatible(mask))) continue;
		scene->forces.addForce(b->id, gravity * b->state->mass);
		if (scene->trackEnergy) work += -gravity.dot(b->state->vel) * b->state->mass * dt;
	}
	if (scene->trackEnergy) scene->energy->addThreadSafe("gravWork", work, false, gravWorkIx);
}

Real PeriodicEngine::getClock() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

bool PeriodicEngine::isActivated() {
	const Real virtNow = scene->time, realNow = getClock();
	const long iterNow = scene->iter;
	if (iterNow < iterLast) nDone = 0;  // O.resetTime(): counting starts again
	if (nDo >= 0 && nDone >= nDo) return false;
	if (firstIterRun > 0 && nDone == 0) {
		if (iterNow < firstIterRun) return false;
		counting = true;
		virtLast = virtNow, realLast = realNow, iterLast = iterNow, nDone++;
		return true;
	}
	if (!counting) {
		counting = true;
		if (!initRun) {
			// without initRun, the first call only starts counting the periods
			virtLast = virtNow, realLast = realNow, iterLast = iterNow;
			return false;
		}
		virtLast = virtNow, realLast = realNow, iterLast = iterNow, nDone++;
		return true;
	}
	if ((virtPeriod > 0 && virtNow - virtLast >= virtPeriod) || (realPeriod > 0 && realNow - realLast >= realPeriod) ||
	    (iterPeriod > 0 && iterNow - iterLast >= iterPeriod)) {
		virtLast = virtNow, realLast = realNow, iterLast = iterNow, nDone++;
		return true;
	}
	return false;
}

namespace {
	std::string intrName(const Interaction& I) { return "#" + std::to_string(I.id1) + "+#" + std::to_string(I.id2); }

	// A potential pair of spheres still apart, by the same test as the Ig2 makes (in its own form, to the bit): then
	// its gap tells when to look again (the approach it waits for, in h), with margins for the rounding of the gap and
	// of the running sum; x2 is the second body's position (or its image's, across a periodic cell)
	YADE_ALWAYS_INLINE bool apartUntil(InteractionContainer::Hot& h, const Vector3r& x1, const Vector3r& x2, Real reach, double approach) {
		const Real d2 = (x2 - x1).squaredNorm();
		if (!(d2 > math::pow2(reach))) return false;
		const double gap = double(math::sqrt(d2) - reach);
		h.until = approach + gap * (1 - 1e-9) - 1e-14 * approach;
		return true;
	}
	YADE_ALWAYS_INLINE bool stillApart(InteractionContainer::Hot& h, const FusedKernel::PosRad* PR, Real factor, double approach) {
		const FusedKernel::PosRad &p1 = PR[h.id1], &p2 = PR[h.id2];
		return apartUntil(h, p1.pos, p2.pos, factor * (p1.rad + p2.rad), approach);
	}
	// A pair crossing the periodic cell keeps its cellDist in its entry: 8 bits per component in `law`'s upper 24 bits
	// (false if a component does not fit: the pair then takes the generic path)
	YADE_ALWAYS_INLINE bool packCells(const Vector3i& c, int& packed) {
		for (int k = 0; k < 3; k++)
			if (c[k] < -128 || c[k] > 127) return false;
		packed = int((unsigned(c[0]) & 0xffu) << 8 | (unsigned(c[1]) & 0xffu) << 16 | (unsigned(c[2]) & 0xffu) << 24);
		return true;
	}
	YADE_ALWAYS_INLINE Vector3i unpackCells(int law) {
		const unsigned u = unsigned(law);
		return Vector3i(int(int8_t(u >> 8)), int(int8_t(u >> 16)), int(int8_t(u >> 24)));
	}
	// the shift of such a pair's second body (as the generic path's, Cell::intrShiftPos and intrShiftVel)
	YADE_ALWAYS_INLINE FusedKernel::Shift shiftOf(const Cell& cell, int law) {
		const Vector3i c = unpackCells(law);
		return { cell.intrShiftPos(c), cell.intrShiftVel(c) };
	}
	// a potential pair of spheres crossing the cell still apart, by the Ig2's own test (Ig2_Sphere_Sphere_ScGeom::goImpl),
	// and, as stillApart, the approach it may sleep until (while the cell does not change: then an image moves with its
	// body only)
	YADE_ALWAYS_INLINE bool stillApartShifted(InteractionContainer::Hot& h, const FusedKernel::PosRad* PR, Real factor, const Cell& cell, double approach) {
		const FusedKernel::PosRad &p1 = PR[h.id1], &p2 = PR[h.id2];
		return apartUntil(h, p1.pos, p2.pos + cell.intrShiftPos(unpackCells(h.law)), factor * (p1.rad + p2.rad), approach);
	}
}

void InteractionLoop::action() {
	Scene&     sc  = *scene;
	const long gen = cacheGeneration();
	for (auto* d : std::initializer_list<Dispatcher*> { geomDispatcher.get(), physDispatcher.get(), lawDispatcher.get() })
		d->scene = scene;
	for (auto& f : geomDispatcher->functors)
		f->scene = scene;
	for (auto& f : physDispatcher->functors)
		f->scene = scene;
	for (auto& f : lawDispatcher->functors)
		f->scene = scene;
	sc.forces.resize(sc.bodies->size());
	const auto cbs = callbacks.empty() ? decltype(callbacksInit())() : callbacksInit();

	auto&        intrs  = sc.interactions->interaction;
	const long   n      = long(intrs.size());
	auto&        bodies = sc.bodies->body;
	const size_t nb     = bodies.size();
	// errors found inside the parallel loop are raised after it (the first exception a functor threw, else `error`)
	std::string        error;
	std::exception_ptr thrown;
	bool        missingBodies = false;

	const int nThreads = ompThreads > 0 ? ompThreads : omp_get_max_threads();
	// Pairs of spheres are handled from contiguous arrays of the bodies' positions, velocities and radii: potential
	// pairs still apart are rejected, and real contacts whose law has a fused kernel are processed, without touching
	// the Interaction, Body, State or Shape objects (see InteractionContainer::Hot)
	IGeomFunctor* sphereFunctor = nullptr;
	Real          sphereFactor  = -1;
	{
		const DispatchEntry& e = geomDispatcher->resolve2(Sphere::staticClassInfo(), Sphere::staticClassInfo());
		if (e.f && static_cast<IGeomFunctor*>(e.f)->sphereDetectionFactor() > 0) {
			sphereFunctor = static_cast<IGeomFunctor*>(e.f);
			sphereFactor  = sphereFunctor->sphereDetectionFactor();
		}
	}
	// The spheres' positions, velocities and radii in the scene's arrays (SphereKinematics): gathered from the objects,
	// with how far any body moved (or grew) since the arrays were written last, unless NewtonIntegrator kept them up
	// to date (and added that motion itself). Potential pairs whose gap exceeds what all the motion since their last
	// check can have closed are not looked at (see SphereKinematics::approach).
	SphereKinematics& K           = sc.kinematics;
	bool              spheresGone = false;  // a body that was a sphere in the arrays is not one any more (erased, new
	                                        // shape), or one moved by a non-finite amount
	if (sphereFunctor && !K.current(nb)) {
		const unsigned long stamp = SphereKinematics::edits.load();  // (before reading the objects)
		double              maxDisp = 0;  // (double, not Real: an OpenMP reduction)
		const size_t        nOld = K.pr.size();
		const Real          reachPerRadius = std::max(Real(1), sphereFactor);  // a radius grown by dr reaches that much further
		K.pr.resize(nb);
		K.va.resize(nb);
		for (size_t i = nOld; i < nb; i++)
			K.pr[i].rad = -1;
		const ClassInfo& sphereClass = Sphere::staticClassInfo();
#pragma omp parallel for schedule(static) num_threads(nThreads) if (nThreads > 1 && nb > 2000) reduction(max : maxDisp) reduction(|| : spheresGone)
		for (size_t i = 0; i < nb; i++) {
			if (i + 8 < nb && bodies[i + 8]) __builtin_prefetch(bodies[i + 8].get());
			if (i + 4 < nb && bodies[i + 4]) {
				const Body& a = *bodies[i + 4];
				if (a.shape) __builtin_prefetch(a.shape.get());
				if (a.state) __builtin_prefetch(a.state.get()), __builtin_prefetch(reinterpret_cast<const char*>(a.state.get()) + 64);
			}
			const Body*          b = bodies[i].get();
			FusedKernel::PosRad& pr = K.pr[i];
			if (b && b->shape && &b->shape->classInfo() == &sphereClass) {
				const Vector3r& x = b->state->pos;
				const Real      r = static_cast<const Sphere&>(*b->shape).radius;
				if (pr.rad >= 0) {
					const double d = double((x - pr.pos).norm() + reachPerRadius * math::abs(r - pr.rad));
					if (!math::isfinite(d)) spheresGone = true;
					maxDisp = std::max(maxDisp, d);
				}
				pr         = { x, r };
				K.va[i]    = { b->state->vel, b->state->angVel };
			} else {
				if (pr.rad >= 0) spheresGone = true;
				pr.rad = -1;
			}
		}
		// the distance between two bodies shrank by at most twice the largest motion
		K.addMotion(maxDisp);
		K.stamp = stamp;
	}
	const auto& quickPR  = K.pr;
	double&     approach = K.approach;
	// O.timingEnabled: time spent in each functor (generic path only), summed per thread and added to its timingDeltas
	const bool timing = Scene::timingEnabled;
	const bool fused  = sphereFastPath && !timing && sphereFunctor;
	InteractionContainer& ic  = *sc.interactions;
	auto&                 hot = ic.hot;
	// what was cached of the interactions is stale when another loop cached it, the functors changed, or Python
	// edited an interaction
	const unsigned long edits = Interaction::edits.load();
	if (hot.size() != intrs.size()) ic.postLoad("");  // (never expected: the container keeps them parallel)
	InteractionContainer::HotKey key { this, hotSerial, gen, edits, nb, sphereFactor, fused };
	if (!(ic.hotKey == key) || spheresGone || !math::isfinite(approach)) {
		for (auto& h : hot)
			h.setKind(HOT_UNKNOWN);
		key.serial = ++hotSerial;
		ic.hotKey  = key;
		if (!math::isfinite(approach)) approach = K.approachLost = 0, K.approachRestarts++;
		nKernels = 0;
	}
	struct FunctorTime {
		Functor*  f;
		long long ns, n;
	};
	// one list per thread the loop may use (an engine's ompThreads can exceed the default)
	std::vector<std::vector<FunctorTime>> times(timing ? std::max(omp_get_max_threads(), ompThreads) : 0);
	auto addTime = [&](Functor* f, std::chrono::steady_clock::time_point t0) {
		long long ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
		auto&     v  = times[omp_in_parallel() ? omp_get_thread_num() : 0];
		for (auto& x : v)
			if (x.f == f) {
				x.ns += ns, x.n++;
				return;
			}
		v.push_back(FunctorTime { f, ns, 1 });
	};

	const Cell* const cell = sc.isPeriodic && sc.cell ? sc.cell.get() : nullptr;
	auto processGeneric = [&](Interaction& I) {
		if (!I.isActive) return;
		if (size_t(I.id1) >= nb || size_t(I.id2) >= nb || !bodies[I.id1] || !bodies[I.id2]) {
			missingBodies = true;
			return;
		}
		if (I.cacheGen != gen) {
			I.geomF = I.physF = I.lawF = nullptr;
			I.cacheGen                 = gen;
		}
		const Body* b1 = bodies[I.id1].get();
		const Body* b2 = bodies[I.id2].get();
		if (!b1->shape || !b2->shape) return;
		if (!I.geomF) {
			const DispatchEntry& e = geomDispatcher->get(*b1->shape, *b2->shape);
			if (!e.f) return;  // no Ig2 for these shapes: they do not interact (documented, not an error)
			if (e.swap) {
				std::swap(I.id1, I.id2);
				std::swap(b1, b2);
				I.cellDist = -I.cellDist;  // (the shift is of the second body)
			}
			I.geomF = e.f;
		}
		const bool     wasReal = I.isReal();
		bool           contact;
		// (a periodic scene: the shift of #2's image, Cell::intrShiftPos)
		const Vector3r shift2 = cell && I.cellDist != Vector3i::Zero() ? cell->intrShiftPos(I.cellDist) : Vector3r::Zero();
		if (timing) {
			auto t0 = std::chrono::steady_clock::now();
			contact = static_cast<IGeomFunctor*>(I.geomF)->go(*b1->shape, *b2->shape, *b1->state, *b2->state, shift2, false, I);
			addTime(I.geomF, t0);
		} else
			contact = static_cast<IGeomFunctor*>(I.geomF)->go(*b1->shape, *b2->shape, *b1->state, *b2->state, shift2, false, I);
		if (!contact) {
			if (wasReal) I.reset();  // the law's contact is gone; the pair stays potential for the collider to judge
			return;
		}
		if (!I.phys) {
			if (!b1->material || !b2->material) {
#pragma omp critical(yadeInteractionLoopError)
				error = "Interaction " + intrName(I) + ": both bodies need a material.";
				I.reset();
				return;
			}
			const DispatchEntry& e = physDispatcher->get(*b1->material, *b2->material);
			if (!e.f) {
#pragma omp critical(yadeInteractionLoopError)
				error = "IPhysDispatcher: no IPhysFunctor accepts the materials " + b1->material->getClassName() + "+" +
				        b2->material->getClassName() + " of interaction " + intrName(I) + " (add a matching Ip2 functor to the InteractionLoop).";
				I.reset();
				return;
			}
			I.physF = e.f;
			// a swapped Ip2 gets the materials in its own order
			if (e.swap) static_cast<IPhysFunctor*>(I.physF)->go(b2->material, b1->material, I);
			else static_cast<IPhysFunctor*>(I.physF)->go(b1->material, b2->material, I);
			if (!I.phys) {
#pragma omp critical(yadeInteractionLoopError)
				error = "Ip2 functor " + I.physF->getClassName() + " did not create physics for interaction " + intrName(I) + ".";
				return;
			}
		}
		if (!I.lawF) {
			const DispatchEntry& e = lawDispatcher->get(*I.geom, *I.phys);
			if (!e.f) {
#pragma omp critical(yadeInteractionLoopError)
				error = "LawDispatcher: no LawFunctor accepts " + I.geom->getClassName() + "+" + I.phys->getClassName() + " of interaction " +
				        intrName(I) + " (add a matching Law2 functor to the InteractionLoop).";
				I.reset();
				return;
			}
			I.lawF = e.f;
		}
		if (!wasReal) I.iterMadeReal = sc.iter;
		bool keep;
		if (timing) {
			auto t0 = std::chrono::steady_clock::now();
			keep    = static_cast<LawFunctor*>(I.lawF)->go(*I.geom, *I.phys, I);
			addTime(I.lawF, t0);
		} else
			keep = static_cast<LawFunctor*>(I.lawF)->go(*I.geom, *I.phys, I);
		if (!keep) I.reset();
	};

	// the generic path: dispatch, Ig2, Ip2, Law2 on the objects; then what is known of the pair goes to `h`
	auto process = [&](Interaction& I, InteractionContainer::Hot& h) __attribute__((noinline)) {
		// (an exception must not leave a parallel region, nor the walk half done: the lanes would be inconsistent)
		try {
			processGeneric(I);
		} catch (...) {
#pragma omp critical(yadeInteractionLoopError)
			if (!thrown) thrown = std::current_exception();
		}
		h.id1 = I.id1, h.id2 = I.id2;
		h.setKind(HOT_UNKNOWN);
		// (the second body a sphere in the arrays; the first one too for the sphere functor, else a body the kernel
		// reads from its objects)
		if (!fused || !I.isActive || !I.geomF || I.cacheGen != gen || size_t(I.id1) >= nb || size_t(I.id2) >= nb || quickPR[I.id2].rad < 0)
			return;
		const bool spheres = I.geomF == sphereFunctor;
		if (spheres && quickPR[I.id1].rad < 0) return;
		// (a pair crossing the periodic cell: its own kinds, its cellDist in the entry)
		int        cells   = 0;
		const bool shifted = cell && I.cellDist != Vector3i::Zero();
		if (shifted && !packCells(I.cellDist, cells)) return;
		if (!I.geom) {
			if (shifted) {
				if (spheres) h.kind = HOT_POTENTIAL_SHIFTED, h.law = cells, h.until = approach;
			} else if (spheres) h.kind = HOT_POTENTIAL, h.until = approach;  // (checked again in the next step)
			else if (static_cast<IGeomFunctor*>(I.geomF)->wallSphereTest() && bodies[I.id1]->shape &&
			         &bodies[I.id1]->shape->classInfo() == &Wall::staticClassInfo())
				h.setKind(HOT_WALL_POTENTIAL);
			return;
		}
		if (!I.phys || !I.lawF) return;
		auto* ig2 = static_cast<IGeomFunctor*>(I.geomF);
		auto* law = static_cast<LawFunctor*>(I.lawF);
		const FusedKernel* row = FusedKernel::find(*ig2, *I.geom, *I.phys, *law);
		if (!row) return;
		int ix = -1;
#pragma omp critical(yadeInteractionLoopKernels)
		{
			for (int j = 0; j < nKernels; j++)
				if (kernels[j].ig2 == ig2 && kernels[j].law == law && kernels[j].row == row) ix = j;
			if (ix < 0 && nKernels < int(kernels.size())) {
				const auto step   = row->step(*ig2, *law, sc.trackEnergy);
				kernels[nKernels] = { ig2, law, row, step, step ? row->batch(step) : nullptr, step ? row->shifted(step) : nullptr };
				ix                = nKernels++;
			}
		}
		if (ix < 0) return;  // (more laws with kernels than slots: the others take the generic path)
		if (shifted && !kernels[ix].shifted) return;
		row->pack(I);
		h.kind = shifted ? HOT_REAL_SHIFTED : HOT_REAL, h.law = ix | cells, h.geom = I.geom.get(), h.phys = I.phys.get();
	};
	for (int j = 0; j < nKernels; j++) {
		kernels[j].step    = kernels[j].row->step(*kernels[j].ig2, *kernels[j].law, sc.trackEnergy);
		kernels[j].batch   = kernels[j].step ? kernels[j].row->batch(kernels[j].step) : nullptr;
		kernels[j].shifted = kernels[j].step ? kernels[j].row->shifted(kernels[j].step) : nullptr;
	}
	sc.forces.resize(nb, nThreads);
	// one interaction: from the arrays when its entry says how, else on the objects
	auto arrays = [&](int thread) {
		return FusedKernel::SphereArrays { K.pr.data(), K.va.data(), sc.forces.forceData(thread), sc.forces.torqueData(thread), sc.dt, bodies.data() };
	};
	// Which entries the walk visits (Schedule): each lane, a contiguous range of the table walked by one thread, keeps
	// its sleeping potential pairs of spheres in its wheel until the approach reaches their `until`, and its other
	// entries in `active` (ascending indices). Made again from the entries' kinds when they were reset, entries moved (a
	// collider's run, Python), the number of threads changed or a walk did not finish; the ranges split the table by
	// index (as the whole-table walk did: the same sums on the fast and the generic path, whatever the entries hold).
	Schedule& S      = sched;
	const int nLanes = nThreads > 1 && n > 1000 ? nThreads : 1;
	if (n > long(std::numeric_limits<int>::max())) throw std::runtime_error("InteractionLoop: more than 2^31 interactions.");
	// (pairs across a periodic cell that changed in this step cannot sleep: their images moved with it)
	const bool cellMoving = cell && cell->hSize != cell->prevHSize;
	const bool rebuild    = S.ic != &ic || S.serial != ic.hotKey.serial || S.layout != ic.layout || int(S.lanes.size()) != nLanes || S.cellMoving != cellMoving;
	S.cellMoving          = cellMoving;
	// the kinds that sleep in the wheels
	auto sleeps = [cellMoving](int kind) { return kind == HOT_POTENTIAL || (kind == HOT_POTENTIAL_SHIFTED && !cellMoving); };
	if (rebuild) {
		S.lanes.resize(nLanes);
		for (int l = 0; l < nLanes; l++)
			S.lanes[l].lo = n * l / nLanes, S.lanes[l].hi = n * (l + 1) / nLanes;
		S.ic = &ic, S.serial = ic.hotKey.serial, S.layout = ic.layout;
	}
	// One lane's step: its entries listed again (rebuild); its sleeping pairs now due, which sleep again if still apart
	// and join the walk in their place if touching; then the walk over its active entries, from which the pairs found
	// apart go to sleep. The loops read what they use in locals (the lambdas capture by reference: their values would
	// be read again from memory after every store into an entry). Entries with a kind have both ids below nb, their
	// second body is a sphere in the arrays and the first one a sphere too, or a wall for the wall kinds (the kinds are
	// reset when the number of bodies changes, a sphere disappears, a body is erased or gets a new shape).
	auto runLane = [&](Schedule::Lane& L, const FusedKernel::SphereArrays& a) {
		InteractionContainer::Hot* const   H      = hot.data();
		const FusedKernel::PosRad* const    PR     = quickPR.data();
		const double                       appr   = approach;  // (not changed during the walk)
		const Real                         factor = sphereFactor;
		const std::shared_ptr<Body>* const B      = bodies.data();
		if (rebuild) {
			L.active.clear();
			L.sleepers.clear();
			for (long i = L.lo; i < L.hi; i++)
				if (sleeps(H[i].kind)) L.sleepers.push_back({ H[i].until, int(i) });
				else L.active.push_back(int(i));
			L.wheel.refill(appr, L.sleepers);
		}
		L.due.clear();
		L.wheel.popDue(appr, L.due);
		if (!L.due.empty()) {
			int* const D  = L.due.data();
			const long nd = long(L.due.size());
			long       w  = 0;
			for (long k = 0; k < nd; k++) {
				if (k + 8 < nd) {
					const InteractionContainer::Hot& f = H[D[k + 8]];
					__builtin_prefetch(PR + f.id1), __builtin_prefetch(PR + f.id2);
					if (k + 16 < nd) __builtin_prefetch(H + D[k + 16], 1);
				}
				InteractionContainer::Hot& h = H[D[k]];
				if (h.kind == HOT_POTENTIAL && stillApart(h, PR, factor, appr)) L.wheel.push(D[k], h.until);
				else if (h.kind == HOT_POTENTIAL_SHIFTED && stillApartShifted(h, PR, factor, *cell, appr)) L.wheel.push(D[k], h.until);
				else D[w++] = D[k];
			}
			if (w) {
				std::sort(D, D + w);
				L.merged.resize(L.active.size() + w);
				std::merge(L.active.begin(), L.active.end(), D, D + w, L.merged.begin());
				L.active.swap(L.merged);
			}
		}
		int* const A    = L.active.data();
		long       kept = 0;
		// the contacts each slot's kernels served (FusedKernel's per-path counters, added after the walk)
		long servedOne[std::tuple_size_v<decltype(kernels)>] = {}, servedFour[std::tuple_size_v<decltype(kernels)>] = {};
		long servedShifted[std::tuple_size_v<decltype(kernels)>] = {};
		// a real contact whose kernel returned false: reset (a pair of spheres is tested from the arrays from the next
		// step on, other pairs go by the objects)
		auto ended = [&](long i, const KernelSlot& ks) {
			InteractionContainer::Hot& h = H[i];
			intrs[i]->reset();
			if (h.kind == HOT_REAL_SHIFTED) {
				if (ks.ig2 == sphereFunctor) h.kind = HOT_POTENTIAL_SHIFTED, h.geom = nullptr, h.until = appr;  // (its cellDist kept in law)
				else h.setKind(HOT_UNKNOWN);
			} else if (ks.ig2 == sphereFunctor) h.kind = HOT_POTENTIAL, h.geom = nullptr, h.until = appr;
			else h.setKind(HOT_UNKNOWN);
		};
		// Real contacts of a slot with a batch kernel wait here until there are four, which it then runs at once; any
		// entry that may add forces to their bodies runs them first (each body's forces are added in the order of the
		// entries: the same sums as the kernel one by one; see the shortcut in `step`). They are kept in `active` when
		// met (at queuePos); those that ended leave it then (the entries kept after them, a few, move down).
		InteractionContainer::Hot* queue[FusedKernel::batchSize];
		long                       queuePos[FusedKernel::batchSize];
		int                        queued = 0, queueSlot = -1;
		auto flush = [&]() __attribute__((noinline)) {
			const KernelSlot& ks   = kernels[queueSlot];
			unsigned          gone = 0;
			if (queued == FusedKernel::batchSize) gone = ks.batch(*ks.ig2, *ks.law, a, queue), servedFour[queueSlot] += queued;
			else
				for (int q = 0; q < queued; q++)
					if (servedOne[queueSlot]++, !ks.step(*ks.ig2, *ks.law, a, queue[q]->id1, queue[q]->id2, *queue[q]->geom, *queue[q]->phys)) gone |= 1u << q;
			for (int q = queued - 1; gone && q >= 0; q--)  // (from the last: the positions of the others stay valid)
				if (gone & (1u << q)) {
					const long p = queuePos[q];
					const int  i = A[p];
					ended(i, ks);
					if (sleeps(H[i].kind)) L.wheel.push(i, H[i].until), std::copy(A + p + 1, A + kept, A + p), kept--;
				}
			queued = 0;
		};
		const bool energyOrder = sc.trackEnergy;
		auto       inQueue     = [&](Body::id_t x, Body::id_t y) {
			for (int q = 0; q < queued; q++)
				if (queue[q]->id1 == x || queue[q]->id2 == x || queue[q]->id1 == y || queue[q]->id2 == y) return true;
			return false;
		};
		// the entry's step; true if it is to wait in the queue instead
		auto step = [&](long i) __attribute__((always_inline)) {
			InteractionContainer::Hot& h = H[i];
			if (h.kind == HOT_POTENTIAL) {
				if (stillApart(h, PR, factor, appr)) return false;
			} else if (h.kind == HOT_WALL_POTENTIAL) {
				// (the first body a wall, the second a sphere in the arrays: the entry is reset when either changes)
				const Body&               wb = *B[h.id1];
				const Wall&               w  = static_cast<const Wall&>(*wb.shape);
				const FusedKernel::PosRad& p2 = PR[h.id2];
				if (math::abs(p2.pos[w.axis] - wb.state->pos[w.axis]) > p2.rad) return false;  // (the Ig2's own test)
			} else if (h.kind == HOT_REAL) {
				const KernelSlot& ks = kernels[h.law];
				if (ks.batch) return true;
				if (!ks.step) {  // (settings of this step the row's kernels do not compute: the generic path)
					if (queued) flush();
					process(*intrs[i], h);
					return false;
				}
				// (a kernel adds forces to its two bodies only: the queue runs first if it holds either of them, the
				// sums of every body then stay in the order of the table; a wall's contacts are not in the queue. With
				// the energies, always: they are summed in the order of the table too.)
				if (queued && (energyOrder || inQueue(h.id1, h.id2))) flush();
				servedOne[h.law]++;
				if (!ks.step(*ks.ig2, *ks.law, a, h.id1, h.id2, *h.geom, *h.phys)) ended(i, ks);
				return false;
			} else if (h.kind == HOT_POTENTIAL_SHIFTED) {
				if (stillApartShifted(h, PR, factor, *cell, appr)) return false;
			} else if (h.kind == HOT_REAL_SHIFTED) {
				const int         slot = h.law & 0xff;
				const KernelSlot& ks   = kernels[slot];
				if (ks.shifted) {
					if (queued && (energyOrder || inQueue(h.id1, h.id2))) flush();
					servedOne[slot]++, servedShifted[slot]++;
					if (!ks.shifted(*ks.ig2, *ks.law, a, h.id1, h.id2, *h.geom, *h.phys, shiftOf(*cell, h.law))) ended(i, ks);
					return false;
				}
			}
			if (queued) flush();
			process(*intrs[i], h);
			return false;
		};
		auto visit = [&](long k) __attribute__((always_inline)) {
			const int i = A[k];
			if (step(i)) {
				InteractionContainer::Hot& h = H[i];
				if (queued && queueSlot != h.law) flush();
				queueSlot = h.law, queue[queued] = &h, queuePos[queued] = kept, queued++;
				A[kept++] = i;
				if (queued == FusedKernel::batchSize) flush();
				return;
			}
			if (sleeps(H[i].kind)) L.wheel.push(i, H[i].until);
			else A[kept++] = i;
		};
		// The entries `2 ahead` positions further are fetched, and for real contacts `ahead` further their geometry
		// and physics and their bodies' data, while this one is computed; only within this lane: another thread may be
		// writing the entries of its own.
		constexpr long ahead = 8;
		const long     na = long(L.active.size()), mid = std::max(0l, na - 2 * ahead);
		for (long k = 0; k < mid; k++) {
			__builtin_prefetch(H + A[k + 2 * ahead], 1);
			const InteractionContainer::Hot& f = H[A[k + ahead]];
			if (f.kind == HOT_REAL) {
				const char* g = reinterpret_cast<const char*>(f.geom);
				const char* p = reinterpret_cast<const char*>(f.phys);
				__builtin_prefetch(g, 1), __builtin_prefetch(g + 64, 1), __builtin_prefetch(g + 128, 1);
				__builtin_prefetch(p, 1), __builtin_prefetch(p + 64, 1);
				// and the two bodies' entries in the arrays and force buffers (random ids: out of cache in large scenes)
				__builtin_prefetch(PR + f.id1), __builtin_prefetch(PR + f.id2);
				__builtin_prefetch(a.va + f.id1), __builtin_prefetch(a.va + f.id2);
				__builtin_prefetch(a.force + f.id1, 1), __builtin_prefetch(a.force + f.id2, 1);
				__builtin_prefetch(a.torque + f.id1, 1), __builtin_prefetch(a.torque + f.id2, 1);
			}
			visit(k);
		}
		for (long k = mid; k < na; k++)
			visit(k);
		if (queued) flush();
		L.active.resize(kept);
		for (size_t j = 0; j < kernels.size(); j++) {
			if (servedOne[j]) kernels[j].row->servedOne.fetch_add(servedOne[j], std::memory_order_relaxed);
			if (servedFour[j]) kernels[j].row->servedFour.fetch_add(servedFour[j], std::memory_order_relaxed);
			if (servedShifted[j]) kernels[j].row->servedShifted.fetch_add(servedShifted[j], std::memory_order_relaxed);
		}
	};
	S.ic = nullptr;  // (until the walk is done: anything escaping it makes the next step rebuild the lanes)
	{
		// (the laws' energies summed per thread, not by atomic adds on one line; folded at the end of the walk)
		struct Deferral {
			EnergyTracker* e;
			~Deferral() {
				if (e) e->endDeferred();
			}
		} deferral { sc.trackEnergy && sc.energy ? sc.energy.get() : nullptr };
		if (deferral.e) deferral.e->beginDeferred(std::max(nThreads, omp_get_max_threads()));
		if (nLanes > 1) {
			// (each thread the same lanes in every step: a contact's data stay with one core, and the forces are
			// summed in the same order in every run with the same number of threads; faster than dynamic blocks)
#pragma omp parallel num_threads(nThreads)
			{
				const int t = omp_get_thread_num(), k = omp_get_num_threads();
				for (int l = t; l < nLanes; l += k)
					runLane(S.lanes[l], arrays(t));
			}
			sc.forces.markUnsynced();
		} else
			runLane(S.lanes[0], arrays(0));
	}
	S.ic = &ic;
	for (auto& v : times)
		for (auto& x : v)
			x.f->timingDeltas->add("go", x.ns, x.n);
	if (missingBodies) {
		std::vector<std::pair<Body::id_t, Body::id_t>> dead;
		for (auto& I : intrs)
			if (size_t(I->id1) >= nb || size_t(I->id2) >= nb || !bodies[I->id1] || !bodies[I->id2]) dead.emplace_back(I->id1, I->id2);
		for (auto& p : dead)
			sc.interactions->erase(p.first, p.second);
	}
	if (thrown) std::rethrow_exception(thrown);
	if (!error.empty()) throw std::runtime_error(error);
	if (!cbs.empty()) callbacksRun(cbs);
}

}  // namespace yade
