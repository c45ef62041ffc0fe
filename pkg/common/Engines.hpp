// Basic global engines: ForceResetter, GravityEngine, PeriodicEngine, and the InteractionLoop.
#pragma once

#include "core/Dispatching.hpp"
#include "pkg/common/Callbacks.hpp"
#include "core/Scene.hpp"
#include "lib/base/SleepWheel.hpp"

#include <array>

namespace yade {

class ForceResetter : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC(ForceResetter, GlobalEngine, "Reset all forces stored in Scene::forces (``O.forces`` in python). Typically, this is the first engine to be run at every step. In addition, reset those energies that should be reset, if energy tracing is enabled.");
	void action() override;
	bool keepsKinematics() const override { return true; }
};

class FieldApplier : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC(FieldApplier, GlobalEngine, "Base for engines applying force files on particles. Not to be used directly.");
};

class GravityEngine : public FieldApplier {
public:
	YADE_CLASS_BASE_DOC_ATTRS(GravityEngine, FieldApplier, "Engine applying constant acceleration to all bodies. DEPRECATED, use :yref:`Newton::gravity` unless you need energy tracking or selective gravity application using groupMask).",
	        ((Vector3r, gravity, (Vector3r::Zero()), 0, "Acceleration [kgms⁻²]"))
	        ((int, mask, 0, 0, "If mask defined, only bodies with corresponding groupMask will be affected by this engine. If 0, all bodies will be affected."))
	        ((bool, warnOnce, true, 0, "For deprecation warning once.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
	EnergyTracker::Slot gravWorkIx;
};

class PeriodicEngine : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(PeriodicEngine, GlobalEngine, "Run Engine::action with given fixed periodicity real time (=wall clock time, computation time), virtual time (simulation time), iteration number), by setting any of those criteria (virtPeriod, realPeriod, iterPeriod) to a positive value. They are all negative (inactive) by default.\n\nThe number of times this engine is activated can be limited by setting nDo>0. If the number of activations will have been already reached, no action will be called even if an active period has elapsed.\n\nIf initRun is set (false by default), the engine will run when called for the first time; otherwise it will only start counting period (realLast etc interal variables) from that point, but without actually running, and will run only once a period has elapsed since the initial run.\n\nThis class should be used directly; rather, derive your own engine which you want to be run periodically.\n\nDerived engines should override Engine::action(), which will be called periodically. If the derived Engine overrides also Engine::isActivated, it should also take in account return value from PeriodicEngine::isActivated, since otherwise the periodicity will not be functional.\n\nExample with :yref:`PyRunner`, which derives from PeriodicEngine; likely to be encountered in python scripts:: \n\n\tPyRunner(realPeriod=5,iterPeriod=10000,command='print O.iter')\t\n\nwill print iteration number every 10000 iterations or every 5 seconds of wall clock time, whiever comes first since it was last run.",
	        ((Real, virtPeriod, 0, 0, "Periodicity criterion using virtual (simulation) time (deactivated if <= 0)"))
	        ((Real, realPeriod, 0, 0, "Periodicity criterion using real (wall clock, computation, human) time in seconds (deactivated if <=0)"))
	        ((long, iterPeriod, 0, 0, "Periodicity criterion using step number (deactivated if <= 0)"))
	        ((long, nDo, -1, 0, "Limit number of executions by this number (deactivated if negative)"))
	        ((bool, initRun, false, 0, "Run the first time we are called as well."))
	        ((long, firstIterRun, 0, 0, "Sets the step number, at each an engine should be executed for the first time (disabled by default)."))
	        ((Real, virtLast, 0, 0, "Tracks virtual time of last run |yupdate|."))
	        ((Real, realLast, 0, 0, "Tracks real time of last run |yupdate|."))
	        ((long, iterLast, 0, 0, "Tracks step number of last run |yupdate|."))
	        ((long, nDone, 0, 0, "Track number of executions (cummulative) |yupdate|."))
	        ((bool, counting, false, Attr::hidden, "Whether the first call happened (periods are counted from it).")));
	bool        isActivated() override;
	static Real getClock();  // seconds, monotonic
};

class InteractionLoop : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(InteractionLoop, GlobalEngine, "Unified dispatcher for handling interaction loop at every step, for parallel performance reasons.\n\n.. admonition:: Special constructor\n\n\tConstructs from 3 lists of :yref:`Ig2<IGeomFunctor>`, :yref:`Ip2<IPhysFunctor>`, :yref:`Law<LawFunctor>` functors respectively; they will be passed to internal dispatchers, which you might retrieve.",
	        ((std::shared_ptr<IGeomDispatcher>, geomDispatcher, (std::make_shared<IGeomDispatcher>()), Attr::readonly, ":yref:`IGeomDispatcher` object that is used for dispatch."))
	        ((std::shared_ptr<IPhysDispatcher>, physDispatcher, (std::make_shared<IPhysDispatcher>()), Attr::readonly, ":yref:`IPhysDispatcher` object used for dispatch."))
	        ((std::shared_ptr<LawDispatcher>, lawDispatcher, (std::make_shared<LawDispatcher>()), Attr::readonly, ":yref:`LawDispatcher` object used for dispatch."))
	        ((std::vector<std::shared_ptr<IntrCallback>>, callbacks, , 0, ":yref:`Callbacks<IntrCallback>` which will be called for every :yref:`Interaction`, if activated."))
	        ((bool, sphereFastPath, true, 0, "Process established sphere-sphere contacts from contiguous arrays of positions and velocities, without touching the bodies (the results are identical; switching it off is for testing)."))
	        ((bool, loopOnSortedInteractions, false, 0, "If true, the main interaction loop will occur on a sorted list of interactions. This is SLOW but useful to workaround floating point force addition non-reproducibility when debugging parallel programs.")));
	void action() override;
	bool keepsKinematics() const override { return true; }
	// the callbacks' functions for this step (their stepInit), and their calls on every real interaction after the walk
	std::vector<std::pair<IntrCallback*, IntrCallback::FuncPtr>> callbacksInit();
	void                                                          callbacksRun(const std::vector<std::pair<IntrCallback*, IntrCallback::FuncPtr>>& cbs);
	long   hotSerial = 0;                   // the loop's number of its last filling of InteractionContainer::hot
	// what InteractionContainer::hot entries mean (kind)
	// (the last two: pairs crossing the periodic cell, their cellDist in `law`'s upper 24 bits, see packCells)
	enum { HOT_UNKNOWN = 0, HOT_POTENTIAL = 1, HOT_REAL = 2, HOT_WALL_POTENTIAL = 3, HOT_REAL_SHIFTED = 4, HOT_POTENTIAL_SHIFTED = 5 };
	// the laws with fused sphere kernels of the real contacts (InteractionContainer::Hot::law indexes this)
	struct KernelSlot {
		IGeomFunctor*              ig2   = nullptr;
		LawFunctor*                law   = nullptr;
		const FusedKernel*         row   = nullptr;  // the table's row for ig2, law and the contacts' classes
		FusedKernel::Kernel        step  = nullptr;  // row's kernel for this step's settings, or nullptr: the generic path
		FusedKernel::BatchKernel   batch = nullptr;  // step's for four contacts at once, or nullptr
		FusedKernel::ShiftedKernel shifted = nullptr;  // step's for contacts crossing the periodic cell, or nullptr
	};
	std::array<KernelSlot, 8> kernels;
	int                       nKernels = 0;
	// which entries of InteractionContainer::hot the loop visits in a step, made for one container, filling of its
	// kinds (hotKey.serial), layout and number of threads: per lane (a contiguous range of the table, one thread's)
	// `active` (ascending indices: real contacts, walls' potential pairs, entries without a kind) every step, the
	// potential pairs of spheres once the approach reaches their `until` (wheel)
	struct Schedule {
		struct Lane {
			long             lo = 0, hi = 0;
			std::vector<int>                 active, due, merged;
			SleepWheel                       wheel;
			std::vector<SleepWheel::Sleeper> sleepers;  // (scratch of the rebuild)
		};
		const InteractionContainer* ic     = nullptr;
		long                        serial = -1;
		unsigned long               layout = 0;
		bool                        cellMoving = false;  // (the periodic cell changed in this step: pairs across it do not sleep)
		std::vector<Lane>           lanes;
	};
	Schedule sched;
	// (also changes with Interaction::edits: a body's new shape needs its interactions' functors resolved again)
	long cacheGeneration() const {
		return (geomDispatcher->generation << 40) ^ (physDispatcher->generation << 20) ^ lawDispatcher->generation ^
		       long(Interaction::edits.load() * 0x9E3779B97F4A7C15ull);
	}
};

}  // namespace yade
