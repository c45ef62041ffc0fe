// Engines: the units run once per step, in the order of O.engines.
#pragma once

#include "core/Serializable.hpp"

namespace yade {

class Scene;

class TimingDeltas : public Serializable {
public:
	YADE_CLASS_BASE_DOC(TimingDeltas, Serializable, "Detailed timing of an engine or functor, filled when :yref:`O.timingEnabled<Omega.timingEnabled>` is true.");
	struct Entry {
		std::string label;
		long long   nsec = 0, count = 0;
	};
	std::vector<Entry> data;
	void               reset() { data.clear(); }
	// adds to the entry `label` (thread-safe)
	void add(const char* label, long long nsec, long long count = 1);
};

class Engine : public Serializable {
public:
	Scene* scene = nullptr;  // set by the scene before action()
	YADE_CLASS_BASE_DOC_ATTRS(Engine, Serializable, "Basic execution unit of simulation, called from the simulation loop (O.engines)",
	        ((bool, dead, false, 0, "If true, this engine will not run at all; can be used for making an engine temporarily deactivated and only resurrect it at a later point."))
	        ((std::string, label, "", 0, "Textual label for this object; must be a valid python identifier, you can refer to it directly from python."))
	        ((int, ompThreads, -1, 0, "Number of threads to be used in the engine. If ompThreads<0 (default), the number will be typically OMP_NUM_THREADS or the number N defined by 'yade -jN' (this behavior can depend on the engine though). This attribute will only affect engines whose code includes openMP parallel regions (e.g. :yref:`InteractionLoop`). This attribute is mostly useful for experiments or when combining :yref:`ParallelEngine` with engines that run parallel regions, resulting in nested OMP loops with different number of threads at each level."))
	        ((long long, execTime, 0, Attr::noSave, "Cumulative time in nanoseconds this Engine took to run (only used if :yref:`O.timingEnabled<Omega.timingEnabled>`\\ ==\\ ``True``)."))
	        ((long long, execCount, 0, Attr::noSave, "Cumulative count this engine was run (only used if :yref:`O.timingEnabled<Omega.timingEnabled>`\\ ==\\ ``True``)."))
	        ((std::shared_ptr<TimingDeltas>, timingDeltas, (std::make_shared<TimingDeltas>()), Attr::readonly | Attr::noSave, "Detailed information about timing inside the Engine itself. Empty unless enabled in the source code and :yref:`O.timingEnabled<Omega.timingEnabled>`\\ ==\\ ``True``.")));
	// whether action() should run this step (PeriodicEngine overrides)
	virtual bool isActivated() { return true; }
	virtual void action() { }
	// true for engines that change no body's state, shape or radius (or, as NewtonIntegrator, keep the scene's
	// SphereKinematics up to date as they do); before any other engine runs, the scene marks those arrays stale
	virtual bool keepsKinematics() const { return false; }
};

class GlobalEngine : public Engine {
public:
	YADE_CLASS_BASE_DOC(GlobalEngine, Engine, "Engine that will generally affect the whole simulation (contrary to PartialEngine).");
};

class PartialEngine : public Engine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(PartialEngine, Engine, "Engine affecting only particular bodies in the simulation, namely those defined in :yref:`ids attribute<PartialEngine::ids>`. See also :yref:`GlobalEngine`.",
	        ((std::vector<int>, ids, , 0, ":yref:`Ids<Body::id>` list of bodies affected by this PartialEngine.")));
	// IndexError naming the engine and the id when an id of `ids` is no body of the scene (negative, past the end,
	// erased): the engines call it before touching their bodies
	void checkIds() const;
};

// the unit vector of a direction attribute `attr` of `who` (ValueError for a zero or non-finite one: no direction to
// normalize), shared by the kinematic and force engines
Vector3r unitDirection(const Vector3r& a, const Serializable& who, const char* attr);

// (functors can give a shared pointer to themselves: the dispatchers keep raw pointers to them, and Python's
// dispFunctor returns the functor; other objects do without the 16 bytes this costs)
class Functor : public Serializable, public std::enable_shared_from_this<Functor> {
public:
	Scene* scene = nullptr;
	YADE_CLASS_BASE_DOC_ATTRS(Functor, Serializable, "Function-like object that is called by Dispatcher, if types of arguments match those the Functor declares to accept.",
	        ((std::string, label, "", 0, "Textual label for this object; must be a valid python identifier, you can refer to it directly from python."))
	        ((std::shared_ptr<TimingDeltas>, timingDeltas, (std::make_shared<TimingDeltas>()), Attr::readonly | Attr::noSave, "Detailed information about timing inside the Dispatcher itself. Empty unless enabled in the source code and O.timingEnabled==True.")));
};

}  // namespace yade
