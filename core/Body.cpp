#include "core/Body.hpp"
#include "core/Interaction.hpp"

#include <cstring>

namespace yade {

YADE_ABSTRACT(Shape)
YADE_PLUGIN(Bound)
YADE_PLUGIN(Material)
YADE_PLUGIN(Body)
void State::postLoad(const std::string& attr) {
	if (attr == "angVel") angMom = ori * inertia.cwiseProduct(ori.conjugate() * angVel);
	else if (attr == "angMom" && inertia.minCoeff() > 0) angVel = ori * (ori.conjugate() * angMom).cwiseQuotient(inertia);
}

void Body::postLoad(const std::string& attr) {
	// (a clump's body is moved from its Clump shape's members: it keeps one; pkg/common/Clump.hpp)
	if (attr == "shape" && isClump() && !(shape && shape->getClassName() == "Clump"))
		throw ValueError("Body #" + std::to_string(id) + " is a clump: its shape must stay a Clump (erase the clump to free its members).");
	Interaction::edits++;
	if (!attr.empty()) Shape::edits++;  // (a shape set from Python; not a scene being loaded: its colliders need not run for it)
}

// State: blockedDOFs is seen from Python and in files as a string of 'xyzXYZ'
YADE_PLUGIN_CUSTOM(State)
void State::yadeDescribe(ClassInfo& ci) {
	yadeDescribeAttrs(ci);
	for (AttrInfo& a : ci.attrs) {
		if (a.name != "blockedDOFs") continue;
		a.flags &= ~Attr::hidden;
		a.type        = VariantIndex<std::string, AttrValue>::value;
		a.cppType     = "string";
		a.defaultText = "";
		a.get = [](const Serializable& s) { return AttrValue(dofToString(static_cast<const State&>(s).blockedDOFs)); };
		a.set = [](Serializable& s, AttrValue&& v) { static_cast<State&>(s).blockedDOFs = dofFromString(std::get<std::string>(v)); };
	}
}

static const char dofChars[] = "xyzXYZ";

unsigned State::dofFromString(const std::string& s) {
	unsigned r = 0;
	for (char c : s) {
		const char* p = std::strchr(dofChars, c);
		if (!p || c == 0) throw ValueError(std::string("Invalid character '") + c + "' in blockedDOFs (only 'xyzXYZ' are allowed).");
		r |= 1u << (p - dofChars);
	}
	return r;
}
std::string State::dofToString(unsigned d) {
	std::string r;
	for (int i = 0; i < 6; i++)
		if (d & (1u << i)) r += dofChars[i];
	return r;
}

void Body::setDynamic(bool d) {
	if (!state) return;
	if (d) state->blockedDOFs = State::DOF_NONE;
	else {
		state->blockedDOFs = State::DOF_ALL;
		state->vel         = Vector3r::Zero();
		state->angVel      = Vector3r::Zero();
	}
}

}  // namespace yade
