// An interaction between two bodies: its geometry (IGeom) and physics (IPhys).
#pragma once

#include "core/Body.hpp"

#include <atomic>

namespace yade {

class IGeom : public Serializable {
public:
	YADE_CLASS_BASE_DOC(IGeom, Serializable, "Geometrical configuration of interaction");
};

class IPhys : public Serializable {
public:
	YADE_CLASS_BASE_DOC(IPhys, Serializable, "Physical (material) properties of :yref:`interaction<Interaction>`.");
};

class Interaction : public Serializable {
public:
	// dispatch resolved once per interaction (InteractionLoop); valid while cacheGen matches the loop's generation.
	// Declared first, with the ids, geom and phys after them: what the contact loop reads is in the first cache lines.
	class Functor* geomF    = nullptr;
	class Functor* lawF     = nullptr;
	long           cacheGen = 0;
	class Functor* physF    = nullptr;

	YADE_CLASS_BASE_DOC_ATTRS(Interaction, Serializable, "Interaction between pair of bodies.",
	        ((Body::id_t, id1, 0, Attr::readonly, ":yref:`Id<Body::id>` of the first body in this interaction."))
	        ((Body::id_t, id2, 0, Attr::readonly, ":yref:`Id<Body::id>` of the second body in this interaction."))
	        ((bool, isActive, true, Attr::triggerPostLoad, "If this flag is set to false, the interaction is ignored by the InteractionLoop."))
	        ((long, iterMadeReal, -1, 0, "Step number at which the interaction was fully (in the sense of geom and phys) created. (Should be touched only by :yref:`IPhysDispatcher` and :yref:`InteractionLoop`, therefore they are made friends of Interaction"))
	        ((std::shared_ptr<IGeom>, geom, , Attr::triggerPostLoad, "Geometry part of the interaction."))
	        ((std::shared_ptr<IPhys>, phys, , Attr::triggerPostLoad, "Physical (material) part of the interaction."))
	        ((Vector3i, cellDist, (Vector3i::Zero()), 0, "Distance of bodies in cell size units, if using periodic boundary conditions; id2 is shifted by this number of cells from its :yref:`State::pos` coordinates for this interaction to exist. Assigned by the collider.\n\n.. warning::\n\t(internal)  cellDist must survive Interaction::reset(), it is only initialized in ctor. Interaction that was cancelled by the constitutive law, was reset() and became only potential must have thepriod information if the geometric functor again makes it real. Good to know after few days of debugging that :-)"))
	        ((int, linIx, -1, Attr::hidden | Attr::noSave, "Index in the linear interaction container. For internal use by InteractionContainer only."))
	        ((long, iterLastSeen, -1, 0, "At which step this interaction was last detected by the collider. InteractionLoop will remove it if InteractionContainer::iterColliderLastRun==scene->iter, InteractionContainer::iterColliderLastRun is positive (some colliders manage interaction deletion themselves, such as :yref:`InsertionSortCollider`) and iterLastSeen<scene->iter."))
	        ((long, iterBorn, -1, 0, "Step number at which the interaction was added to simulation.")));

	// counts changes of geom, phys or isActive made from outside the InteractionLoop (Python, loading), of a body's
	// shape, and of the set of bodies; the loop forgets what it cached of the interactions when it changes
	static std::atomic<unsigned long> edits;
	void postLoad(const std::string&) override { edits++; }

	Interaction() = default;
	Interaction(Body::id_t a, Body::id_t b) : id1(a), id2(b) { }
	bool isReal() const { return geom && phys; }
	// drop geometry and physics; the interaction becomes potential (virtual)
	void reset() {
		geom.reset();
		phys.reset();
		iterMadeReal = -1;
		lawF         = nullptr;  // the law depends on the geometry and physics classes
	}
};

}  // namespace yade
