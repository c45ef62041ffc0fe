// Functors and dispatchers: a dispatcher picks, for a type (or a pair of types), the functor registered for
// the nearest base classes, and caches the choice in a matrix indexed by the classes' dispatch indices.
#pragma once

#include <atomic>
#include <mutex>

#include "core/Containers.hpp"
#include "core/Engine.hpp"
#include "core/Interaction.hpp"
#include "core/Kinematics.hpp"

namespace yade {

class Scene;

class BoundFunctor : public Functor {
public:
	YADE_CLASS_BASE_DOC(BoundFunctor, Functor, "Functor for creating/updating :yref:`Body::bound`.");
	virtual std::vector<std::string> argTypes() const { return {}; }
	// updates b's bound; sweep is the length by which to enlarge it (Verlet distance)
	virtual void go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) { }
};

class IGeomFunctor : public Functor {
public:
	YADE_CLASS_BASE_DOC(IGeomFunctor, Functor, "Functor for creating/updating :yref:`Interaction::geom` objects.");
	virtual std::vector<std::string> argTypes() const { return {}; }
	// returns whether there is geometrical contact; creates or updates I->geom. `force` creates geometry regardless of distance.
	virtual bool go(const Shape& s1, const Shape& s2, const State& st1, const State& st2, const Vector3r& shift2, bool force, Interaction& I) { return false; }
	// a functor for two spheres that rejects a potential contact exactly when |x2-x1| > factor*(r1+r2) returns the
	// factor, which lets the InteractionLoop reject such pairs from contiguous position arrays (no body access)
	virtual Real sphereDetectionFactor() const { return -1; }
	// true if this functor (Wall+Sphere) finds no contact for a pair that is not real exactly when the sphere's centre
	// is further than its radius from the wall along the wall's axis (the InteractionLoop then tests such pairs from
	// its arrays and the wall's objects)
	virtual bool wallSphereTest() const { return false; }
};

class IPhysFunctor : public Functor {
public:
	YADE_CLASS_BASE_DOC(IPhysFunctor, Functor, "Functor for creating/updating :yref:`Interaction::phys` objects.");
	virtual std::vector<std::string> argTypes() const { return {}; }
	virtual void go(const std::shared_ptr<Material>& m1, const std::shared_ptr<Material>& m2, Interaction& I) { }
};

class LawFunctor : public Functor {
public:
	YADE_CLASS_BASE_DOC(LawFunctor, Functor, "Functor for applying constitutive laws on :yref:`interactions<Interaction>`.");
	virtual std::vector<std::string> argTypes() const { return {}; }
	// returns false if the interaction should be erased (made potential)
	virtual bool go(IGeom& g, IPhys& p, Interaction& I) { return true; }

	// (the fused kernels that run laws on the fast path are registered apart: FusedKernel below)
};

// A fused kernel runs an Ig2 and a Law2 on a real contact in one call, from the scene's contiguous per-body arrays
// (SphereKinematics) instead of the objects, with the results of ig2.go followed by law.go, to the bit. The kernels are
// made by pkg/dem/FusedContact.hpp from a geometry's and a law's stateless formulas; this is their table: one row per
// (Ig2, geometry, physics, Law2) combination, registered by YADE_FUSED_KERNEL in the law's own file. A row serves the
// exact classes of the Ig2, the geometry and the law, and the physics or a class derived from it (the law reads it as
// its own: Cundall-Strack's kernel on a CohFrictPhys contact that the dispatcher gave it).
struct FusedKernel {
	using PosRad = SphereKinematics::PosRad;
	using VelAng = SphereKinematics::VelAng;
	// the arrays and this thread's force buffers
	struct SphereArrays {
		const PosRad*                pr;
		const VelAng*                va;
		Vector3r *                   force, *torque;  // this thread's buffers of the ForceContainer, sized for all bodies
		Real                         dt;
		const std::shared_ptr<Body>* bodies;  // (for kernels whose first body is not a sphere: a wall, read from its objects)
	};
	// one contact: the geometry update and the law, the forces and torques added to the two bodies' entries only;
	// false when the contact is gone (the loop then resets the interaction). The second body is a sphere in the
	// arrays; the first one too, or (a wall) read from its objects.
	using Kernel = bool (*)(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& g, IPhys& p);
	// four contacts c at once (in the walk's order), the arithmetic in the lanes of vector registers, the forces added
	// one contact after the other: Kernel's results on each; returns a bit (1 << k) for each contact gone
	using BatchKernel = unsigned (*)(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, InteractionContainer::Hot* const* c);
	static constexpr int batchSize = 4;
	// a contact crossing the periodic cell: the second body's image at x2 + dx, moving at v2 + dv (Cell::intrShiftPos,
	// Cell::intrShiftVel of the interaction's cellDist), and Kernel's results with it
	struct Shift {
		Vector3r dx, dv;
	};
	using ShiftedKernel = bool (*)(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& g, IPhys& p, const Shift& s);

	const ClassInfo *ig2, *geom, *phys, *law;
	// the kernel for this step's settings of the two functors and the scene's energy tracking, or nullptr: the
	// contacts then take the generic path in this step
	Kernel (*step)(const IGeomFunctor& ig2, const LawFunctor& law, bool trackEnergy) = nullptr;
	// step's batch kernel, or nullptr
	BatchKernel (*batch)(Kernel step) = nullptr;
	// step's kernel for contacts crossing the periodic cell, or nullptr (they take the generic path)
	ShiftedKernel (*shifted)(Kernel step) = nullptr;
	// may move I's geometry and physics into one allocation (when nothing else refers to them), so that the kernel
	// finds them next to each other in memory
	void (*pack)(Interaction& I) = nullptr;
	// contacts served so far by the kernels of this row, one at a time and four at a time (the per-path counters
	// of the tests: a fast path silently switched off cannot pass)
	mutable std::atomic<long> servedOne { 0 }, servedFour { 0 };
	// (of servedOne, the contacts crossing the periodic cell)
	mutable std::atomic<long> servedShifted { 0 };

	std::string               name() const;  // "Ig2+Law2" (the per-path counters' key)
	static void               add(FusedKernel* row);
	static const FusedKernel* find(const IGeomFunctor& ig2, const IGeom& g, const IPhys& p, const LawFunctor& law);
	static const std::vector<FusedKernel*>& rows();
};

// The functor chosen for one cell of a dispatch matrix.
struct DispatchEntry {
	Functor* f       = nullptr;
	bool     swap    = false;
	bool     known   = false;  // resolved already
};

// Shared machinery of the four dispatchers: functors in a list, a lazily filled matrix over class indices.
class DispatcherBase {
public:
	// index of the root family classes (Shape, Material, IGeom, IPhys)
	const DispatchEntry& resolve1(const ClassInfo& c);
	const DispatchEntry& resolve2(const ClassInfo& c1, const ClassInfo& c2);
	DispatcherBase() : generation(newGeneration()) { }
	// (a copy starts with an empty matrix of its own)
	DispatcherBase(const DispatcherBase& o) : generation(newGeneration()) { (void)o; }
	DispatcherBase& operator=(const DispatcherBase&) {
		invalidate();
		return *this;
	}
	// (between steps only: the functors change, nothing resolves at the same time)
	void invalidate() {
		std::lock_guard<std::mutex> l(fill);
		ready.store(false, std::memory_order_relaxed);
		matrix.clear();
		generation = newGeneration();
	}
	long        generation;  // unique among all dispatchers, changes whenever the functors change
	static long newGeneration();

protected:
	virtual std::vector<std::pair<Functor*, std::vector<std::string>>> functorTypes() const = 0;
	virtual bool                                                       symmetric() const { return true; }
	// The matrix is filled lazily, by the threads of the InteractionLoop at once: an entry is computed under `fill`
	// and published by its `known` flag (release; read with acquire), the matrix made once, published by `ready`.
	std::vector<DispatchEntry>                                         matrix;
	size_t                                                             nClasses = 0;
	std::mutex                                                         fill;
	std::atomic<bool>                                                  ready { false };
	const DispatchEntry* knownEntry(size_t ix) const {
		if (!ready.load(std::memory_order_acquire)) return nullptr;
		const DispatchEntry& e = matrix[ix];
		return __atomic_load_n(&e.known, __ATOMIC_ACQUIRE) ? &e : nullptr;
	}
};

class Dispatcher : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC(Dispatcher, GlobalEngine, "Engine dispatching control to its associated functors, based on types of argument it receives. This abstract base class provides no functionality in itself.");
};

class BoundDispatcher : public Dispatcher, public DispatcherBase {
public:
	YADE_CLASS_BASE_DOC_ATTRS(BoundDispatcher, Dispatcher, "Dispatcher calling :yref:`functors<BoundFunctor>` based on received argument type(s).",
	        ((std::vector<std::shared_ptr<BoundFunctor>>, functors, , Attr::triggerPostLoad, "Functors active in the dispatch mechanism [overridden]."))
	        ((bool, activated, true, 0, "Whether the engine is activated (only should be changed by the collider)"))
	        ((Real, sweepDist, 0, 0, "Distance by which enlarge all bounding boxes, to prevent collider from being run at every step (only should be changed by the collider)."))
	        ((Real, minSweepDistFactor, 0.2, 0, "Minimal distance by which enlarge all bounding boxes; superseeds computed value of sweepDist when lower that (minSweepDistFactor x sweepDist). Updated by the collider. |yupdate|."))
	        ((Real, targetInterv, -1, 0, "see :yref:`InsertionSortCollider::targetInterv` |yupdate|"))
	        ((Real, updatingDispFactor, -1, 0, "see :yref:`InsertionSortCollider::updatingDispFactor` |yupdate|")));
	void action() override;
	bool isActivated() override { return activated; }
	void postLoad(const std::string&) override { invalidate(); }
	// updates the bound of one body
	void processBody(Body& b, Real sweep);

protected:
	std::vector<std::pair<Functor*, std::vector<std::string>>> functorTypes() const override;
};

class IGeomDispatcher : public Dispatcher, public DispatcherBase {
public:
	YADE_CLASS_BASE_DOC_ATTRS(IGeomDispatcher, Dispatcher, "Dispatcher calling :yref:`functors<IGeomFunctor>` based on received argument type(s).",
	        ((std::vector<std::shared_ptr<IGeomFunctor>>, functors, , Attr::triggerPostLoad, "Functors active in the dispatch mechanism [overridden].")));
	void postLoad(const std::string&) override { invalidate(); }
	// the functor for a pair of shapes, or nullptr (a missing Ig2 is not an error: bodies pass through each other)
	const DispatchEntry& get(const Shape& s1, const Shape& s2) { return resolve2(s1.classInfo(), s2.classInfo()); }
	// creates geometry for an interaction regardless of distance (utils.createInteraction)
	bool explicitAction(Scene& scene, const std::shared_ptr<Body>& b1, const std::shared_ptr<Body>& b2, Interaction& I, bool force);

protected:
	std::vector<std::pair<Functor*, std::vector<std::string>>> functorTypes() const override;
};

class IPhysDispatcher : public Dispatcher, public DispatcherBase {
public:
	YADE_CLASS_BASE_DOC_ATTRS(IPhysDispatcher, Dispatcher, "Dispatcher calling :yref:`functors<IPhysFunctor>` based on received argument type(s).",
	        ((std::vector<std::shared_ptr<IPhysFunctor>>, functors, , Attr::triggerPostLoad, "Functors active in the dispatch mechanism [overridden].")));
	void postLoad(const std::string&) override { invalidate(); }
	const DispatchEntry& get(const Material& m1, const Material& m2) { return resolve2(m1.classInfo(), m2.classInfo()); }
	// creates physics for I; throws if no functor accepts the pair of materials
	void explicitAction(const std::shared_ptr<Material>& m1, const std::shared_ptr<Material>& m2, Interaction& I);

protected:
	std::vector<std::pair<Functor*, std::vector<std::string>>> functorTypes() const override;
};

class LawDispatcher : public Dispatcher, public DispatcherBase {
public:
	YADE_CLASS_BASE_DOC_ATTRS(LawDispatcher, Dispatcher, "Dispatcher calling :yref:`functors<LawFunctor>` based on received argument type(s).",
	        ((std::vector<std::shared_ptr<LawFunctor>>, functors, , Attr::triggerPostLoad, "Functors active in the dispatch mechanism [overridden].")));
	void postLoad(const std::string&) override { invalidate(); }
	const DispatchEntry& get(const IGeom& g, const IPhys& p) { return resolve2(g.classInfo(), p.classInfo()); }

protected:
	std::vector<std::pair<Functor*, std::vector<std::string>>> functorTypes() const override;
	bool                                                       symmetric() const override { return false; }
};

// human-readable name of a functor's argument types, for messages
std::string functorTypesString(const std::vector<std::string>& t);

}  // namespace yade
