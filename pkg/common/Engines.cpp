#include "pkg/common/Engines.hpp"
#include "pkg/common/Shapes.hpp"

#include <chrono>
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

	auto&        intrs  = sc.interactions->interaction;
	const long   n      = long(intrs.size());
	auto&        bodies = sc.bodies->body;
	const size_t nb     = bodies.size();
	// errors found inside the parallel loop are raised after it
	std::string error;
	bool        missingBodies = false;

	// potential sphere-sphere pairs are rejected from contiguous arrays, without touching the bodies
	Functor* sphereFunctor = nullptr;
	Real     sphereFactor  = -1;
	for (auto& f : geomDispatcher->functors)
		if (f && f->sphereDetectionFactor() > 0) {
			sphereFunctor = f.get();
			sphereFactor  = f->sphereDetectionFactor();
			break;
		}
	if (sphereFunctor) {
		quickPos.resize(nb);
		quickRad.resize(nb);
		quickVel.resize(nb);
		quickAngVel.resize(nb);
		const ClassInfo& sphereClass = Sphere::staticClassInfo();
		for (size_t i = 0; i < nb; i++) {
			const Body* b = bodies[i].get();
			if (b && b->shape && &b->shape->classInfo() == &sphereClass) {
				quickPos[i]    = b->state->pos;
				quickVel[i]    = b->state->vel;
				quickAngVel[i] = b->state->angVel;
				quickRad[i]    = static_cast<const Sphere&>(*b->shape).radius;
			} else
				quickRad[i] = -1;
		}
	}

	// O.timingEnabled: time spent in each functor, summed per thread and added to its timingDeltas after the loop
	const bool timing = Scene::timingEnabled;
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

	const bool fastPath = sphereFastPath && !timing;
	auto process = [&](Interaction& I) {
		if (!I.isActive) return;
		if (sphereFunctor && I.geomF == sphereFunctor && I.cacheGen == gen && size_t(I.id1) < nb && size_t(I.id2) < nb) {
			const Body::id_t id1 = I.id1, id2 = I.id2;
			const Real       r1 = quickRad[id1], r2 = quickRad[id2];
			if (r1 >= 0 && r2 >= 0) {
				// potential pair still apart: the same test as the Ig2 makes
				if (!I.geom && (quickPos[id2] - quickPos[id1]).squaredNorm() > math::pow2(sphereFactor * (r1 + r2))) return;
				// established contact: geometry from the arrays, then the law; no Body, State or Shape access
				if (fastPath && I.phys && I.lawF && I.geom) {
					bool contact = static_cast<IGeomFunctor*>(I.geomF)->goSpheres(quickPos[id1], quickVel[id1], quickAngVel[id1], r1, quickPos[id2],
					                                                                quickVel[id2], quickAngVel[id2], r2, I);
					if (!contact) {
						I.reset();
						return;
					}
					if (!static_cast<LawFunctor*>(I.lawF)->go(*I.geom, *I.phys, I)) I.reset();
					return;
				}
			}
		}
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
			}
			I.geomF = e.f;
		}
		const bool wasReal = I.isReal();
		bool       contact;
		if (timing) {
			auto t0 = std::chrono::steady_clock::now();
			contact = static_cast<IGeomFunctor*>(I.geomF)->go(*b1->shape, *b2->shape, *b1->state, *b2->state, Vector3r::Zero(), false, I);
			addTime(I.geomF, t0);
		} else
			contact = static_cast<IGeomFunctor*>(I.geomF)->go(*b1->shape, *b2->shape, *b1->state, *b2->state, Vector3r::Zero(), false, I);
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

	int nThreads = ompThreads > 0 ? ompThreads : omp_get_max_threads();
	sc.forces.resize(nb, nThreads);
	if (nThreads > 1 && n > 1000) {
#pragma omp parallel for schedule(guided, 64) num_threads(nThreads)
		for (long i = 0; i < n; i++)
			process(*intrs[i]);
	} else {
		for (long i = 0; i < n; i++)
			process(*intrs[i]);
	}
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
	if (!error.empty()) throw std::runtime_error(error);
}

}  // namespace yade
