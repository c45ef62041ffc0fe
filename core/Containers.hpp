// The scene's containers: bodies, interactions, forces, materials.
#pragma once

#include "core/Interaction.hpp"
#include "core/Kinematics.hpp"

#include <limits>
#include <unordered_map>

namespace yade {

class BodyContainer : public Serializable {
public:
	YADE_CLASS_BASE_DOC_ATTRS(BodyContainer, Serializable, "Standard body container for a scene",
	        ((std::vector<std::shared_ptr<Body>>, body, , Attr::hidden, "The bodies, indexed by id; erased bodies leave an empty slot.")));
	using iterator = std::vector<std::shared_ptr<Body>>::iterator;
	size_t                       size() const { return body.size(); }
	bool                         exists(Body::id_t id) const { return id >= 0 && size_t(id) < body.size() && body[id]; }
	const std::shared_ptr<Body>& operator[](Body::id_t id) const { return body[id]; }
	// checked access: IndexError "Body id out of range." (negative ids count from the end when allowNegative)
	const std::shared_ptr<Body>& at(long id, bool allowNegative = false) const;
	Body::id_t                   insert(const std::shared_ptr<Body>& b, long iter = -1, Real time = -1);  // IndexError if b->id is set
	Body::id_t                   insertAtId(const std::shared_ptr<Body>& b, Body::id_t id, long iter = -1, Real time = -1);
	bool                         erase(Body::id_t id);
	void                         clear() { body.clear(), bodiesChanged(); }
	iterator                     begin() { return body.begin(); }
	iterator                     end() { return body.end(); }

private:
	// a body slot was filled again, emptied or all were: the sphere arrays are stale, and what the InteractionLoop
	// knew of the interactions too (kernels read bodies other than spheres from their objects)
	static void bodiesChanged() { SphereKinematics::bump(), Interaction::edits++; }
};

class InteractionContainer : public Serializable {
public:
	YADE_CLASS_BASE_DOC_ATTRS(InteractionContainer, Serializable, "Access to :yref:`interactions<Interaction>` of simulation, by using \n\n#. id's of both :yref:`Bodies<Body>` of the interactions, e.g. ``O.interactions[23,65]``\n#. iteraction over the whole container::\n\n\tfor i in O.interactions: print(i.id1,i.id2)\n\n.. note::\n\tIteration silently skips interactions that are not :yref:`real<Interaction.isReal>`.",
	        ((std::vector<std::shared_ptr<Interaction>>, interaction, , Attr::hidden, "All interactions, real and potential."))
	        ((bool, serializeSorted, false, 0, "Sort interactions by ids before saving (makes files comparable).")));
	size_t size() const { return interaction.size(); }
	// adds a new interaction; false if one between those bodies exists already
	bool   insert(const std::shared_ptr<Interaction>& i);
	// removes; false if there was none
	bool   erase(Body::id_t id1, Body::id_t id2);
	// nullptr if none
	const std::shared_ptr<Interaction>& find(Body::id_t id1, Body::id_t id2) const;
	Interaction*                        findRaw(Body::id_t id1, Body::id_t id2) const;  // (null if none; thread-safe reading)
	// interactions of one body (real and potential)
	std::vector<std::shared_ptr<Interaction>> withBody(Body::id_t id) const;
	void   clear();
	size_t countReal() const;
	void   eraseNonReal();
	// removes every interaction for which pred(I) is true, keeping the order of the others (the collider keeps the
	// order in space, see orderBy, which the contact loop's threads follow)
	template <class Pred> size_t eraseIf(Pred pred);
	void   postLoad(const std::string&) override;  // rebuilds the index
	// Orders the interactions by key, the smaller of their bodies' keys (bodyKey by body id; noKey, or an id beyond
	// it, sorts last), ties in their present order, if `force` or if more than 1/64 of them are out of that order by
	// more than `slack` (below the largest key before them); true if it did (layout bumped)
	static constexpr int noKey = std::numeric_limits<int>::max();
	bool   orderBy(const std::vector<int>& bodyKey, int slack, bool force = false);
	std::vector<std::shared_ptr<Interaction>>::iterator begin() { return interaction.begin(); }

	// What the InteractionLoop keeps of each interaction, in a vector parallel to `interaction` (same index, same
	// order), so that it can walk the pairs without touching the Interaction objects: the ids, and for pairs it
	// recognised (kind != 0), whether they are a potential pair of spheres or a real contact it has a fused kernel
	// for (with raw pointers to the contact's geometry and physics). The container keeps the vector parallel
	// (insert, erase, load); new entries have kind 0, which means "look at the object".
	struct Hot {
		Body::id_t id1, id2;
		int        kind = 0, law = 0;
		IGeom*     geom = nullptr;
		union {
			IPhys* phys = nullptr;  // real contacts (null for the other kinds but potential pairs)
			double until;           // potential pairs: the InteractionLoop's approach they wait for
		};
		void setKind(int k) { kind = k, phys = nullptr; }  // (any kind but a potential pair's)
	};
	std::vector<Hot> hot;
	// set by clear(): the collider's data are out of date and it must run in the next step (it resets this)
	bool collidersMustRun = false;
	// what the entries' kinds were filled under: which loop, its serial number for that filling (a loop used on two
	// scenes notices), the dispatch generation, Interaction::edits, the number of body slots (entries with a kind have
	// both ids below it), the sphere functor's detection factor, whether kernels were allowed (sphereFastPath, timing)
	struct HotKey {
		const void*   owner  = nullptr;
		long          serial = -1, gen = -1;
		unsigned long edits  = 0;
		size_t        nb     = 0;
		Real          factor = -1;
		bool          fused  = false;
		bool operator==(const HotKey& o) const {
			return owner == o.owner && serial == o.serial && gen == o.gen && edits == o.edits && nb == o.nb && factor == o.factor && fused == o.fused;
		}
	};
	HotKey hotKey;
	// bumped whenever entries appear, disappear or move (what indexes them is then stale)
	unsigned long layout = 0;
	std::vector<std::shared_ptr<Interaction>>::iterator end() { return interaction.end(); }

private:
	// per body id: the other body's id -> the interaction (its index in `interaction` is Interaction::linIx, so that
	// moving interactions in the vector changes no map)
	std::vector<std::unordered_map<Body::id_t, Interaction*>> adj;
	void                                                link(size_t ix);
	std::vector<int>                                    orderKey, orderCount, orderPerm;  // (orderBy's scratch)
};

// Forces and torques acting on bodies during one step, plus permanent ones that persist.
// Inside OpenMP parallel regions each thread accumulates into its own buffer (no locks); sync() sums them.
class ForceContainer {
public:
	ForceContainer();
	// read access: call sync() first when threads have been adding (the engines and Python accessors do)
	const Vector3r& getForce(Body::id_t id) const { return size_t(id) < size_ ? force[0][id] : zero; }
	const Vector3r& getTorque(Body::id_t id) const { return size_t(id) < size_ ? torque[0][id] : zero; }
	const Vector3r& getPermForce(Body::id_t id) const { return size_t(id) < permForce.size() ? permForce[id] : zero; }
	const Vector3r& getPermTorque(Body::id_t id) const { return size_t(id) < permTorque.size() ? permTorque[id] : zero; }
	// force plus the permanent force
	Vector3r        totalForce(Body::id_t id) const { return getForce(id) + getPermForce(id); }
	Vector3r        totalTorque(Body::id_t id) const { return getTorque(id) + getPermTorque(id); }
	// thread-safe inside parallel regions when resize() was called before for the ids used
	void            addForce(Body::id_t id, const Vector3r& f);
	void            addTorque(Body::id_t id, const Vector3r& t);
	// the same for the hot loops: id known to be within size(), thread index given
	void            addForceUnchecked(Body::id_t id, const Vector3r& f, int thread) {
                force[thread][id] += f;
                if (thread) synced.store(false, std::memory_order_relaxed);
	}
	void addTorqueUnchecked(Body::id_t id, const Vector3r& t, int thread) {
		torque[thread][id] += t;
		if (thread) synced.store(false, std::memory_order_relaxed);
	}
	// the buffers of one thread, for kernels adding to many bodies (ids within size()); call markUnsynced() when a
	// thread other than 0 wrote to them
	Vector3r* forceData(int thread) { return force[thread].data(); }
	Vector3r* torqueData(int thread) { return torque[thread].data(); }
	void      markUnsynced() { synced.store(false, std::memory_order_relaxed); }
	// makes room for body id (IndexError for a negative id; not inside a parallel region)
	void            grow(Body::id_t id);
	void            setPermForce(Body::id_t id, const Vector3r& f);
	void            setPermTorque(Body::id_t id, const Vector3r& t);
	bool            permForceUsed() const { return permUsed; }
	// zero the forces of this step; resetAll also the permanent ones
	void            reset(bool resetAll = false);
	// room for n bodies and (at least) `threads` threads' buffers
	void            resize(size_t n, int threads = 0);
	void            sync();
	size_t          size() const { return size_; }
	long            syncCount = 0;
	std::vector<Vector3r> permForce, permTorque;  // saved with the scene
	bool            permUsed = false;

private:
	std::vector<std::vector<Vector3r>> force, torque;  // [thread][body]; thread 0 holds the synced sum
	size_t                             size_  = 0;
	std::atomic<bool>                  synced { true };  // (written by several threads: relaxed atomic)
	Vector3r                           zero   = Vector3r::Zero();
};

template <class Pred> size_t InteractionContainer::eraseIf(Pred pred) {
	size_t w = 0, n = interaction.size();
	for (size_t r = 0; r < n; r++) {
		auto& I = interaction[r];
		if (pred(*I)) {
			adj[I->id1].erase(I->id2);
			adj[I->id2].erase(I->id1);
			I->linIx = -1;
			continue;
		}
		if (w != r) {
			interaction[w]        = std::move(interaction[r]);
			interaction[w]->linIx = int(w);
			hot[w]                = hot[r];
		}
		w++;
	}
	interaction.resize(w);
	hot.resize(w);
	if (w != n) layout++;
	return n - w;
}

}  // namespace yade
