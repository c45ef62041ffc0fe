// The scene: all data of one simulation plus its engines.
#pragma once

#include "core/Cell.hpp"
#include "core/Containers.hpp"
#include "core/Engine.hpp"
#include "core/Kinematics.hpp"

#include <atomic>
#include <map>
#include <mutex>
#include <omp.h>

namespace yade {

class EnergyTracker : public Serializable {
public:
	YADE_CLASS_BASE_DOC_ATTRS(EnergyTracker, Serializable, "Storage for tracing energies. Only to be used if O.trackEnergy is True.",
	        ((std::vector<std::string>, names, , Attr::hidden, "Names of the energies, in order of first use."))
	        ((std::vector<Real>, energies, , 0, "Energy values, in linear array"))
	        ((std::vector<int>, resetStep, , Attr::hidden, "Whether an energy is reset every step (1) or accumulated (0).")));
	EnergyTracker() { reserveSlots(); }
	// room for the names, so that adding one from a parallel region never moves the values of others
	void reserveSlots() {
		names.reserve(64);
		energies.reserve(64);
		resetStep.reserve(64);
	}
	// add to the energy `name` (reset: it is zeroed at the start of every step, by ForceResetter)
	void add(const std::string& name, Real val, bool reset = false);
	// where an add site found its energy: valid while `serial` is this tracker's (each tracker has its own, renewed
	// when it is cleared or loaded), so that the hot loops neither build nor compare the name
	struct Slot {
		unsigned long serial = 0;
		int           id     = -1;
	};
	// the same from inside OpenMP parallel regions; slot (one per call site) saves the name lookup
	void addThreadSafe(const char* name, Real val, bool reset, Slot& slot);
	void addThreadSafe(const char* name, Real val, bool reset) {
		Slot s;
		addThreadSafe(name, val, reset, s);
	}
	// this thread's deferred sum of a known energy (slot), or nullptr (then add by addDeferrable); valid until the
	// thread adds an energy new to its sums
	YADE_ALWAYS_INLINE Real* deferredSum(const Slot& slot) {
		if (!deferred || slot.serial != serial.v) return nullptr;
		auto& p = partial[omp_get_thread_num()];
		return size_t(slot.id) < p.size() ? &p[slot.id] : nullptr;
	}
	// addThreadSafe, inline for its common case: a deferred add (below) at a known slot from a thread whose sums have room
	YADE_ALWAYS_INLINE void addDeferrable(const char* name, Real val, bool reset, Slot& slot) {
		if (Real* p = deferredSum(slot)) *p += val;
		else addThreadSafe(name, val, reset, slot);
	}
	int  findId(const std::string& name) const;
	Real get(const std::string& name) const;  // KeyError if unknown
	Real total() const;
	void clear();
	void resetResettables();
	void postLoad(const std::string&) override { reserveSlots(), serial.renew(); }
	// Adds between these two calls (from a parallel region opened between them, or from the calling thread) go to
	// per-thread sums, folded into the energies in thread order by endDeferred (the threads do not contend for one
	// cache line with atomic adds, and the sums do not depend on timing); threads: at least the team's size.
	void beginDeferred(int threads);
	void endDeferred();

private:
	std::vector<std::vector<Real>> partial;  // [thread][energy id]
	bool                           deferred = false;
	// (a copy of a tracker gets a serial of its own: the two may add different names later)
	struct Serial {
		unsigned long v = ++serials;
		Serial()        = default;
		Serial(const Serial&) : v(++serials) { }
		Serial& operator=(const Serial&) { return renew(), *this; }
		void    renew() { v = ++serials; }
	} serial;
	static std::atomic<unsigned long> serials;
};

class Scene : public Serializable {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Scene, Serializable, "Object comprising the whole simulation.",
	        ((Real, dt, 1e-8, 0, "Current timestep for integration."))
	        ((long, iter, 0, Attr::readonly, "Current iteration (computational step) number"))
	        ((bool, subStepping, false, 0, "Whether we currently advance by one engine in every step (rather than by single run through all engines)."))
	        ((int, subStep, -1, Attr::readonly | Attr::noSave, "Number of sub-step; not to be changed directly. -1 means to run loop prologue (cell integration), 0…n-1 runs respective engines (n is number of engines), n runs epilogue (increment step number and time."))
	        ((Real, time, 0, Attr::readonly, "Simulation time (virtual time) [s]"))
	        ((Real, speed, 0, Attr::readonly | Attr::noSave, "Current calculation speed [iter/s]"))
	        ((long, stopAtIter, 0, 0, "Iteration after which to stop the simulation."))
	        ((Real, stopAtTime, 0, 0, "Time after which to stop the simulation"))
	        ((bool, isPeriodic, false, Attr::readonly, "Whether periodic boundary conditions are active."))
	        ((bool, trackEnergy, false, 0, "Whether energies are being traced."))
	        ((bool, doSort, false, Attr::readonly, "Used, when new body is added to the scene."))
	        ((bool, runInternalConsistencyChecks, true, Attr::hidden, "Run internal consistency check, right before the very first simulation step."))
	        ((int, selectedBody, -1, 0, "Id of body that is selected by the user"))
	        ((std::vector<std::string>, tags, , 0, "Arbitrary key=value associations (tags like mp3 tags: author, date, version, description etc.)"))
	        ((std::vector<std::shared_ptr<Engine>>, engines, , Attr::hidden, "Engines sequence in the simulation."))
	        ((std::vector<std::shared_ptr<Material>>, materials, , Attr::hidden, "Container of shared materials. Add elements using :yref:`MaterialContainer.append`."))
	        ((std::shared_ptr<BodyContainer>, bodies, (std::make_shared<BodyContainer>()), Attr::hidden, "Bodies"))
	        ((std::shared_ptr<InteractionContainer>, interactions, (std::make_shared<InteractionContainer>()), Attr::hidden, "Interactions"))
	        ((std::shared_ptr<EnergyTracker>, energy, (std::make_shared<EnergyTracker>()), Attr::hidden, "Energy values, if energy tracking is enabled."))
	        ((std::shared_ptr<Cell>, cell, , Attr::hidden, "Information on periodicity; only should be used if Scene::isPeriodic (null otherwise: O.periodic=True makes it)."))
	        ((std::vector<std::shared_ptr<Serializable>>, miscParams, , Attr::hidden, "Store for arbitrary Serializable objects; will set static parameters during deserialization (primarily for GLDraw functors which otherwise have no attribute access)"))
	        ((std::vector<Vector3r>, permForces, , Attr::hidden, "Permanent forces (saved copy of the force container's)."))
	        ((std::vector<Vector3r>, permTorques, , Attr::hidden, "Permanent torques (saved copy of the force container's).")));

	ForceContainer forces;
	SphereKinematics kinematics;  // (not saved: filled again from the bodies)
	// O.timingEnabled: engines' execTime/execCount are measured (program-wide, as in the original)
	static inline bool timingEnabled = false;
	// engines assigned from inside a step take effect at the start of the next one
	std::vector<std::shared_ptr<Engine>> nextEngines;
	bool                                 nextEnginesSet = false;
	bool                                 dtSetByUser = false;
	long                                 runLimit    = 0;  // the stopAtIter that O.run(N) set (0: none)

	// runs the engines once and advances iter and time (or one engine with subStepping); a periodic scene's cell is
	// integrated first (the prologue, subStep -1), and put back as it was if an engine of the step throws
	void moveToNextTimeStep();
	// O.periodic: true makes a default cell (unless periodic already), false removes the cell
	void setPeriodic(bool p);
	// tags as key/value
	std::string getTag(const std::string& key, bool& found) const;
	void        setTag(const std::string& key, const std::string& value);
	void        delTag(const std::string& key);
	std::vector<std::string> tagKeys() const;
	void        fillDefaultTags();
	void        postLoad(const std::string&) override;
	// copies the permanent forces between the force container and the saved attributes
	void        storePermForces();
};

}  // namespace yade
