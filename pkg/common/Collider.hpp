// Collision detection: finds pairs of bodies whose bounds overlap and makes potential interactions of them.
#pragma once

#include "core/Dispatching.hpp"
#include "core/Scene.hpp"

namespace yade {

class Collider : public GlobalEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Collider, GlobalEngine, "Abstract class for finding spatial collisions between bodies. \n\n.. admonition:: Special constructor\n\n\tDerived colliders (unless they override ``pyHandleCustomCtorArgs``) can be given list of :yref:`BoundFunctors <BoundFunctor>` which is used to initialize the internal :yref:`boundDispatcher <Collider.boundDispatcher>` instance.",
	        ((std::shared_ptr<BoundDispatcher>, boundDispatcher, (std::make_shared<BoundDispatcher>()), Attr::readonly, ":yref:`BoundDispatcher` object that is used for creating :yref:`bounds <Body.bound>` on collider's request as necessary."))
	        ((int, avoidSelfInteractionMask, 0, 0, "This mask is used to avoid the interactions inside a group of particles. To do so, the particles must have the exact same mask and that mask should have one bit in common with this :yref:`avoidSelfInteractionMask<Collider.avoidSelfInteractionMask>` as for their binary representations.")));
	// What decides whether two bodies may interact at all (masks, clumps): a body's group mask and clump.
	struct Membership {
		int        groupMask;
		Body::id_t clumpId;
		bool       clumpMember;
		explicit Membership(const Body& b) : groupMask(b.groupMask), clumpId(b.clumpId), clumpMember(b.isClumpMember()) { }
	};
	bool mayCollide(const Membership& b1, const Membership& b2) const;
};

// Sweep-and-prune interface of the original; the pairs are found with a uniform grid over the bounds (see
// doc/decisions.md): the set of potential interactions is the same, every pair of overlapping bounds.
class InsertionSortCollider : public Collider {
public:
	YADE_CLASS_BASE_DOC_ATTRS(InsertionSortCollider, Collider, "Collider with O(n log(n)) complexity, using :yref:`Aabb` for bounds.\n\nAt the initial step, Bodies' bounds (along sortAxis) are first std::sort'ed along this (sortAxis) axis, then collided. The initial sort has :math:`O(n^2)` complexity, see `Colliders' performance <https://yade-dem.org/index.php/Colliders_performace>`_ for some information (There are scripts in examples/collider-perf for measurements).\n\nInsertion sort is used for sorting the bound list that is already pre-sorted from last iteration, where each inversion calls checkOverlap which then handles either overlap (by creating interaction if necessary) or its absence (by deleting interaction if it is only potential).\n\nBodies without bounding volume (such as clumps) are handled gracefully and never collide. Deleted bodies are handled gracefully as well.\n\n**Stride** can be used to avoid running collider at every step by enlarging the particle's bounds, tracking their displacements and only re-run if they might have gone out of that bounds (see `Verlet list <http://en.wikipedia.org/wiki/Verlet_list>`_ for brief description and background) .",
	        ((int, sortAxis, 0, 0, "Axis for the initial contact detection."))
	        ((bool, sortThenCollide, false, 0, "Separate sorting and colliding phase; it is MUCH slower, but all interactions are processed at every step; this effectively makes the collider non-persistent, not remembering last state. (The default behavior relies on the fact that inversions during insertion sort are overlaps of bounding boxes that just started/ceased to exist, and only processes those; this makes the collider much more efficient.)"))
	        ((int, targetInterv, 100, 0, "(experimental) Target number of iterations between bound update, used to define a smaller sweep distance for slower grains if >0, else always use 1*verletDist. Useful in simulations with strong velocity contrasts between slow bodies and fast bodies."))
	        ((Real, updatingDispFactor, -1, 0, "(experimental) Displacement factor used to trigger bound update: the bound is updated only if updatingDispFactor*disp>sweepDist when >0, else all bounds are updated."))
	        ((Real, verletDist, -.5, 0, "Length by which to enlarge particle bounds, to avoid running collider at every step. Stride disabled if zero. Negative value will trigger automatic computation, so that the real value will be \\|verletDist\\| × minimum spherical particle radius; if there are no spherical particles, it will be disabled. The actual length added to one bound can be only a fraction of verletDist when :yref:`InsertionSortCollider::targetInterv` is > 0."))
	        ((Real, minSweepDistFactor, 0.1, 0, "Minimal distance by which enlarge all bounding boxes; superseeds computed value of verletDist when lower that (minSweepDistFactor x verletDist)."))
	        ((Real, fastestBodyMaxDist, 0, Attr::noSave, "Normalized maximum displacement of the fastest body since last run; if >= 1, we could get out of bboxes and will trigger full run. |yupdate|"))
	        ((int, numReinit, 0, Attr::readonly | Attr::noSave, "Cummulative number of bound array re-initialization."))
	        ((int, numAction, 0, Attr::readonly | Attr::noSave, "Cummulative number of collision detection."))
	        ((bool, doSort, false, 0, "Do forced resorting of interactions."))
	        ((bool, keepListsShort, false, 0, "if true remove bounds of non-existent or unbounded bodies from the lists |yupdate|; turned true automatically in MPI mode and if bodies are erased with :yref:`BodyContainer.enableRedirection`=True."))
	        ((bool, smartInsertErase, false, 0, "Use an algorithm optimized for heavy insert/delete (avoid initializing everything from scratch)."))
	        ((bool, allowBiggerThanPeriod, false, 0, "If true, tests on bodies sizes will be disabled, and the simulation will run normaly even if bodies larger than period are found. It can be useful when the periodic problem include e.g. a floor modelized with wall/box/facet.\nBe sure you know what you are doing if you touch this flag. The result is undefined if one large body moves out of the (0,0,0) period."))
	        ((long, lastBodyCount, -1, Attr::hidden, "Number of body slots at the last run (a change triggers a run)."))
	        ((Real, effectiveVerletDist, -1, Attr::hidden, "The Verlet distance actually used (after the automatic computation)."))
	        ((Real, overlapTolerance, 1e-7, 0, "Tolerance on determining overlap. In rare cases different parts of the code can inconsistently lead to different results in terms of overlap, with false negative by spheres.containsPoint(...) resulting in infinite loop and/or floating point exceptions."))
	        ((bool, periodic, false, Attr::readonly, "Whether the collider is in periodic mode (read-only; for debugging) |yupdate|"))
	        ((Matrix3r, hSizeAtRun, (Matrix3r::Zero()), Attr::hidden, "The periodic cell's hSize at the last run (its change since then may bring images of bodies nearer: isActivated)."))
	        ((Vector3r, cellSpan, (Vector3r::Ones()), Attr::hidden, "At the last run, per axis: 1 plus the spread of the bodies' periods (an interaction's cellDist is at most this in absolute value).")));
	bool isActivated() override;
	void action() override;
	bool keepsKinematics() const override { return true; }
private:
	long   lastRunIter   = -1;
	void   detectPairs();
	std::vector<std::pair<int, int>> pairs;          // found overlapping pairs (scratch)
	std::vector<int>                 cellStart, cellBodies, bodyCell, cellFill;  // grid scratch
	std::vector<int>                 bodyKey;  // per body slot: its grid cell (InteractionContainer::orderBy)
	int                              keySlack = 0;
	// what the pair search reads of each bounded body, contiguous (instead of Body -> Bound objects for every candidate)
	struct Box {
		Vector3r   min, max;
		int        id;  // (the slot)
		Membership m;
	};
	// (scratch kept from run to run: a collider running often would otherwise allocate, and the allocator return,
	// large blocks in every run, each costing page faults)
	std::vector<Box>                              small, big, keep;
	std::vector<Real>                             ext, keepExt, sortedExt;
	std::vector<std::vector<std::pair<int, int>>> part;
	std::vector<std::vector<long>>                missing;
	// What isActivated needs of each body's bound, contiguous: the reference position and the squared sweep length
	// (negative: nothing to check; NaN: run); valid for refsScene while SphereKinematics::edits equals refsStamp, i.e.
	// no bound, shape or body can have changed but in this collider's own runs (which fill it again)
	struct alignas(4 * sizeof(Real)) SweepRef {
		Vector3r refPos;
		Real     s2;
	};
	std::vector<SweepRef> refs;
	unsigned long         refsStamp = ~0ul;
	// Shape::edits at the last run (a change: a run); from its making on (a collider loaded with a scene does not run
	// only for having been loaded: restarts stay bit-exact)
	unsigned long         shapeEditsAtRun = Shape::edits.load();
	const Scene*          refsScene = nullptr;  // (the same engines may run on two scenes in turn)
	bool                  checkObjects(Real cellMargin = 0);  // isActivated on the Body, State and Bound objects; fills refs
	// The periodic cell (doc/DESIGN.md): the pairs over the bounds wrapped into the cell, with their cellDist
	// (pairCells, parallel to pairs); isActivated's margin for the cell's change since the last run (half the largest
	// motion it can have given an image of a body relative to another: a run when a body moved more than its sweep
	// less this; NaN: run)
	void                  detectPairsPeri();
	Real                  cellMargin() const;
	std::vector<Vector3i> pairCells;
	struct PeriBox {
		Vector3r   min, max;  // (wrapped into the cell, unsheared coordinates; a big body's as they are)
		Vector3i   period;
		int        id;
		Membership m;
	};
	std::vector<PeriBox>               periSmall, periMid, periBig, periKeep;  // (scratch kept from run to run, as above)
	std::vector<std::vector<Vector3i>> partCells;
	// whether a body that is not a sphere (turning, unless evenAtRest) has an extent no longer inside its bound
	bool                  turnedOut(const Body& b, bool evenAtRest = false);
	void                  setFunctorsScene();
	// (isActivated's shortcut, valid while sweepBound: the approach at the last check of all bodies, the smallest
	// margin a sphere in the arrays had left in its sweep then, the other bounded bodies)
	bool                  sweepBound      = false;
	double                approachAtCheck = 0;
	long                  restartsAtCheck = 0;
	Real                  minSphereMargin = 0;
	std::vector<int>      nonSpheres;
};

}  // namespace yade
