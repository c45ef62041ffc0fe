// A body and its four parts: Shape (geometry), State (motion), Material, Bound (for collision detection).
#pragma once

#include <atomic>

#include "core/Serializable.hpp"

namespace yade {

class Shape : public Serializable {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Shape, Serializable, "Geometry of a body",
	        ((Vector3r, color, (Vector3r(1, 1, 1)), 0, "Color for rendering (normalized RGB)."))
	        ((bool, wire, false, 0, "Whether this Shape is rendered using color surfaces, or only wireframe (can still be overridden by global config of the renderer)."))
	        ((bool, highlight, false, 0, "Whether this Shape will be highlighted when rendered.")));
	// dispatch index of the concrete class
	int getClassIndex() const { return classInfo().classIndex; }
	// bumped whenever a shape changes size or is replaced (from Python: any attribute of a Shape, Facet.setVertices,
	// Body.shape): the bounds are stale then, and the collider runs at its next step
	static inline std::atomic<unsigned long> edits { 0 };
};

class Bound : public Serializable {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Bound, Serializable, "Object bounding part of space taken by associated body; might be larger, used to optimize collision detection",
	        ((int, lastUpdateIter, 0, 0, "record iteration of last reference position update |yupdate|"))
	        ((Vector3r, refPos, (Vector3r::Constant(math::NaN())), 0, "Reference position, updated at current body position each time the bound dispatcher update bounds |yupdate|"))
	        ((Real, sweepLength, 0, 0, "The length used to increase the bounding boxe size, can be adjusted on the basis of previous displacement if :yref:`BoundDispatcher::targetInterv`>0. |yupdate|"))
	        ((Vector3r, color, (Vector3r(1, 1, 1)), 0, "Color for rendering this object"))
	        ((Vector3r, min, (Vector3r::Constant(math::NaN())), 0, "Lower corner of box containing this bound (and the :yref:`Body` as well)"))
	        ((Vector3r, max, (Vector3r::Constant(math::NaN())), 0, "Upper corner of box containing this bound (and the :yref:`Body` as well)")));
};

class State : public Serializable {
public:
	// blocked degrees of freedom as bits: x, y, z, rotation x, y, z
	enum { DOF_NONE = 0, DOF_X = 1, DOF_Y = 2, DOF_Z = 4, DOF_RX = 8, DOF_RY = 16, DOF_RZ = 32 };
	static constexpr unsigned DOF_ALL = 63, DOF_XYZ = 7, DOF_RXRYRZ = 56;
	static unsigned dofFromString(const std::string& s);  // throws ValueError for a letter outside 'xyzXYZ'
	static std::string dofToString(unsigned dofs);
	bool isBlocked(int axis) const { return blockedDOFs & (1u << axis); }

	// (the fields the per-step loops read first: NewtonIntegrator reads the first three cache lines only)
	YADE_CLASS_BASE_DOC_ATTRS(State, Serializable, "State of a body (spatial configuration, internal variables).",
	        ((unsigned, blockedDOFs, 0, Attr::hidden, "Degrees of freedom where linear/angular velocity will be always constant (equal to zero, or to an user-defined value), regardless of applied force/torque. String that may contain 'xyzXYZ' (translations and rotations)."))
	        ((bool, isDamped, true, 0, "Damping in :yref:`Newtonintegrator` can be deactivated for individual particles by setting this variable to FALSE. E.g. damping is inappropriate for particles in free flight under gravity but it might still be useful in passive particles that are nearly static."))
	        ((Real, mass, 0, 0, "Mass of this body"))
	        ((Vector3r, pos, (Vector3r::Zero()), 0, "Current position."))
	        ((Vector3r, vel, (Vector3r::Zero()), 0, "Current linear velocity."))
	        ((Vector3r, angVel, (Vector3r::Zero()), 0, "Current angular velocity"))
	        ((Vector3r, inertia, (Vector3r::Zero()), 0, "Inertia of associated body, in local coordinate system."))
	        ((Quaternionr, ori, (Quaternionr::Identity()), 0, "Current orientation."))
	        ((Vector3r, angMom, (Vector3r::Zero()), 0, "Current angular momentum"))
	        ((Vector3r, refPos, (Vector3r::Zero()), 0, "Reference position"))
	        ((Quaternionr, refOri, (Quaternionr::Identity()), 0, "Reference orientation"))
	        ((Real, densityScaling, -1, 0, "|yupdate| see :yref:`GlobalStiffnessTimeStepper::targetDt`.")));
};

class Material : public Serializable {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Material, Serializable, "Material properties of a :yref:`body<Body>`.",
	        ((int, id, -1, Attr::readonly, "Numeric id of this material; is non-negative only if this Material is shared (i.e. in O.materials), -1 otherwise. This value is set automatically when the material is inserted to the simulation via :yref:`O.materials.append<MaterialContainer.append>`. (This id was necessary since before boost::serialization was used, shared pointers were not tracked properly; it might disappear in the future)"))
	        ((std::string, label, "", 0, "Textual identifier for this material; can be used for shared materials lookup in :yref:`MaterialContainer`."))
	        ((Real, density, 1000, 0, "Density of the material [kg/m³]")));
	// a new State of the class this material needs (State for all materials so far)
	virtual std::shared_ptr<State> newAssocState() const { return std::make_shared<State>(); }
};

class Interaction;

class Body : public Serializable {
public:
	using id_t                    = int;
	static constexpr id_t ID_NONE = -1;
	enum { FLAG_BOUNDED = 1, FLAG_ASPHERICAL = 2 };

	YADE_CLASS_BASE_DOC_ATTRS(Body, Serializable, "A particle, basic element of simulation; interacts with other bodies.",
	        ((id_t, id, ID_NONE, Attr::readonly, "Unique id of this body."))
	        ((int, groupMask, 1, 0, "Bitmask for determining interactions."))
	        ((int, flags, FLAG_BOUNDED, Attr::readonly, "Bits of various body-related flags. *Do not access directly*. In c++, use isDynamic/setDynamic, isBounded/setBounded, isAspherical/setAspherical. In python, use :yref:`Body.dynamic`, :yref:`Body.bounded`, :yref:`Body.aspherical`."))
	        ((std::shared_ptr<Material>, material, , 0, ":yref:`Material` instance associated with this body."))
	        ((std::shared_ptr<State>, state, (std::make_shared<State>()), 0, "Physical :yref:`state<State>`."))
	        ((std::shared_ptr<Shape>, shape, , Attr::triggerPostLoad, "Geometrical :yref:`Shape`."))
	        ((std::shared_ptr<Bound>, bound, , 0, ":yref:`Bound`, approximating volume for the purposes of collision detection."))
	        ((id_t, clumpId, ID_NONE, Attr::readonly, "Id of clump this body makes part of; invalid number if not part of clump; see :yref:`Body::isStandalone`, :yref:`Body::isClump`, :yref:`Body::isClumpMember` properties. \n\nNot meant to be modified directly from Python, use :yref:`O.bodies.appendClumped<BodyContainer.appendClumped>` instead."))
	        ((long, chain, -1, 0, "Id of chain to which the body belongs."))
	        ((long, iterBorn, -1, 0, "Step number at which the body was added to simulation."))
	        ((Real, timeBorn, -1, 0, "Time at which the body was added to simulation.")));

	bool isDynamic() const { return !state || state->blockedDOFs != State::DOF_ALL; }
	void setDynamic(bool d);
	bool isBounded() const { return flags & FLAG_BOUNDED; }
	void setBounded(bool d) { flags = d ? (flags | FLAG_BOUNDED) : (flags & ~FLAG_BOUNDED); }
	bool isAspherical() const { return flags & FLAG_ASPHERICAL; }
	void setAspherical(bool d) { flags = d ? (flags | FLAG_ASPHERICAL) : (flags & ~FLAG_ASPHERICAL); }
	bool isClump() const { return clumpId != ID_NONE && id == clumpId; }
	bool isClumpMember() const { return clumpId != ID_NONE && id != clumpId; }
	bool isStandalone() const { return clumpId == ID_NONE; }
	bool maskOk(int mask) const { return mask == 0 || (groupMask & mask); }
	bool maskCompatible(int mask) const { return groupMask & mask; }
	// (a new shape: what the InteractionLoop knew of this body's interactions is stale, see Interaction::edits)
	void postLoad(const std::string&) override;
};

}  // namespace yade
