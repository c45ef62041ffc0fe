// Python against the loop: every entry point from Python into the scene is an access, which runs only while no step
// does (doc/DESIGN.md, "Python against the loop"; the loop's side is in core/Omega). Entry points of the binding are
// wrapped by YADE_ACCESS(f) (or open a SceneAccess themselves); the scene() helpers of the binding refuse to be used
// outside one while the loop runs, so that a missing wrapper is an error in the tests, not a race at the prompt.
#pragma once

#include "core/Omega.hpp"

#include <Python.h>
#include <stdexcept>
#include <utility>

namespace yade { namespace py {

// this thread's nesting of accesses (only the outermost one takes part in the protocol) and whether that one counts
// in Omega::accessesInside (initial-exec: the binding is linked into the program; no __tls_get_addr call per access)
struct AccessNesting {
	int  depth   = 0;
	bool counted = false;
};
inline __attribute__((tls_model("initial-exec"))) thread_local AccessNesting accessNesting;

// Called with the GIL held. Waits (GIL released) until the loop is parked between two steps or not active, and keeps
// it so until destroyed; nested ones, and those in the thread that runs the steps (a PyRunner), do nothing.
class SceneAccess {
	bool counted = false;

public:
	SceneAccess() {
		AccessNesting& t = accessNesting;
		if (t.depth++ > 0) return;
		Omega& o = Omega::instance();
		o.accessesInside++;  // (before looking: a loop starting now parks for it; see Omega::parkState)
		if (!o.active()) {   // the common case at the prompt: nothing runs
			counted = t.counted = true;
			return;
		}
		if (o.stepsHere()) {  // a PyRunner: part of the step
			o.accessesInside--;
			return;
		}
		counted = t.counted = true;
		while (o.active() && o.parkState.load() != Omega::isParked) {
			o.accessRequests++;
			o.accessesInside--;
			o.accessEnded();
			PyThreadState* st = PyEval_SaveThread();
			o.waitParked();
			PyEval_RestoreThread(st);
			o.accessesInside++;
			o.accessRequests--;
		}
		o.accessCount.fetch_add(1, std::memory_order_relaxed);
	}
	~SceneAccess() {
		AccessNesting& t = accessNesting;
		if (--t.depth > 0 || !counted) return;
		t.counted = false;
		Omega& o      = Omega::instance();
		o.accessesInside--;
		o.accessEnded();
	}
	SceneAccess(const SceneAccess&) = delete;
	SceneAccess& operator=(const SceneAccess&) = delete;
	// true while the calling thread may touch the scene: inside an access, running the steps, or nothing runs
	static bool allowed() {
		const Omega& o = Omega::instance();
		return accessNesting.depth > 0 || o.stepsHere() || !o.active();
	}
};

// The scene of the binding's entry points (throws if used outside an access while the loop runs: a missing wrapper)
inline Scene& accessedScene() {
	if (!SceneAccess::allowed()) throw std::logic_error("internal error: the scene was reached from Python outside an access while the simulation runs (a binding function lacks YADE_ACCESS).");
	return *Omega::instance().scene();
}

// Wraps a function or member function as an access: Guarded<&f>::call has f's signature (a member function becomes a
// function of the object's reference first), so Boost.Python deduces the same signature and keywords apply unchanged.
template <auto F> struct Guarded;
template <class R, class... A, R (*F)(A...)> struct Guarded<F> {
	static R call(A... a) {
		SceneAccess g;
		return F(std::forward<A>(a)...);
	}
};
template <class C, class R, class... A, R (C::*F)(A...)> struct Guarded<F> {
	static R call(C& c, A... a) {
		SceneAccess g;
		return (c.*F)(std::forward<A>(a)...);
	}
};
template <class C, class R, class... A, R (C::*F)(A...) const> struct Guarded<F> {
	static R call(const C& c, A... a) {
		SceneAccess g;
		return (c.*F)(std::forward<A>(a)...);
	}
};
#define YADE_ACCESS(f) (&::yade::py::Guarded<f>::call)

}}  // namespace yade::py
