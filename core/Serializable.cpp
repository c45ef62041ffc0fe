#include "core/Serializable.hpp"
#include "core/Kinematics.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace yade {

ClassInfo& Serializable::staticClassInfo() {
	static ClassInfo* ci = [] {
		auto* c = new ClassInfo("Serializable", nullptr, "Base class for all serializable objects: their attributes can be set by "
		                                                 "keyword in the constructor, read and written from Python, saved and loaded.",
		                        typeid(Serializable));
		return c;
	}();
	return *ci;
}
namespace {
	struct SerializableRegistrar {
		SerializableRegistrar() { ClassRegistry::add(Serializable::staticClassInfo()); }
	} serializableRegistrarInstance;

	std::map<std::string, ClassInfo*>& registryMap() {
		static std::map<std::string, ClassInfo*> m;
		return m;
	}
	bool& indicesDirty() {
		static bool d = true;
		return d;
	}
	// The indexable families: classes below one of these roots get a dispatch index.
	const char* indexableRoots[] = { "Shape", "State", "Material", "Bound", "IGeom", "IPhys" };

	void assignIndices() {
		if (!indicesDirty()) return;
		indicesDirty() = false;
		std::map<const ClassInfo*, int> counters;
		for (const ClassInfo* cc : ClassRegistry::all()) {
			auto* c = const_cast<ClassInfo*>(cc);
			for (const ClassInfo* a = c; a; a = a->base) {
				bool isRoot = std::any_of(std::begin(indexableRoots), std::end(indexableRoots), [&](const char* r) { return a->name == r; });
				if (isRoot) {
					c->indexRoot  = a;
					c->classIndex = counters[a]++;
					break;
				}
			}
		}
	}
}

void ClassRegistry::finalize() { assignIndices(); }
void ClassRegistry::add(ClassInfo& ci) {
	registryMap()[ci.name] = &ci;
	indicesDirty()         = true;
}
const ClassInfo* ClassRegistry::find(const std::string& name) {
	assignIndices();
	auto it = registryMap().find(name);
	return it == registryMap().end() ? nullptr : it->second;
}
const ClassInfo& ClassRegistry::get(const std::string& name) {
	const ClassInfo* c = find(name);
	if (!c) throw TypeError("Unknown class '" + name + "'.");
	return *c;
}
std::vector<const ClassInfo*> ClassRegistry::all() {
	std::vector<const ClassInfo*> v;
	for (auto& kv : registryMap())
		v.push_back(kv.second);
	std::stable_sort(v.begin(), v.end(), [](const ClassInfo* a, const ClassInfo* b) { return a->depth() < b->depth(); });
	return v;
}
SerPtr ClassRegistry::create(const std::string& name) {
	const ClassInfo& c = get(name);
	if (!c.factory) throw TypeError("Class " + name + " is abstract and cannot be instantiated.");
	return c.factory();
}

bool ClassInfo::isA(const ClassInfo& other) const {
	for (const ClassInfo* c = this; c; c = c->base)
		if (c == &other) return true;
	return false;
}
const AttrInfo* ClassInfo::findAttr(const std::string& n) const {
	for (const ClassInfo* c = this; c; c = c->base)
		for (const AttrInfo& a : c->attrs)
			if (a.name == n) return &a;
	return nullptr;
}
std::vector<const AttrInfo*> ClassInfo::allAttrs() const {
	std::vector<const ClassInfo*> chain;
	for (const ClassInfo* c = this; c; c = c->base)
		chain.push_back(c);
	std::vector<const AttrInfo*> out;
	for (auto it = chain.rbegin(); it != chain.rend(); ++it)
		for (const AttrInfo& a : (*it)->attrs)
			out.push_back(&a);
	return out;
}

const char* attrTypeName(size_t tag) {
	static const char* names[] = { "bool",     "int",      "long",        "Real",         "string",     "Vector2r",    "Vector2i",
		                       "Vector3r", "Vector3i", "Vector6r",    "Vector6i",     "Matrix3r",   "Matrix6r",    "Quaternionr",
		                       "AlignedBox3r", "vector<int>", "vector<Real>", "vector<Vector3r>", "vector<string>", "shared_ptr", "vector<shared_ptr>" };
	static_assert(sizeof(names) / sizeof(names[0]) == std::variant_size_v<AttrValue>, "attrTypeName out of sync with AttrValue");
	return tag < std::variant_size_v<AttrValue> ? names[tag] : "?";
}

AttrValue Serializable::getAttr(const std::string& name) const {
	const AttrInfo* a = classInfo().findAttr(name);
	if (!a) throw AttributeError("'" + getClassName() + "' object has no attribute '" + name + "'");
	return a->get(*this);
}
void Serializable::setAttr(const std::string& name, AttrValue v) {
	const AttrInfo* a = classInfo().findAttr(name);
	if (!a) throw AttributeError("'" + getClassName() + "' object has no attribute '" + name + "'");
	if (v.index() != a->type) throw TypeError("Attribute " + getClassName() + "." + name + " has type " + a->cppType + ".");
	a->set(*this, std::move(v));
	SphereKinematics::bump();  // (any object: it may be a body's state or shape)
	if (a->has(Attr::triggerPostLoad)) postLoad(name);
}

namespace {
	SerPtr cloneRec(const Serializable& src, std::map<const Serializable*, SerPtr>& seen) {
		const ClassInfo& ci = src.classInfo();
		if (!ci.factory) throw TypeError("Cannot clone an instance of abstract class " + ci.name + ".");
		SerPtr dst = ci.factory();
		seen[&src] = dst;
		auto copyPtr = [&](const SerPtr& p) -> SerPtr {
			if (!p) return p;
			auto it = seen.find(p.get());
			if (it != seen.end()) return it->second;
			return cloneRec(*p, seen);
		};
		for (const AttrInfo* a : ci.allAttrs()) {
			AttrValue v = a->get(src);
			if (auto* p = std::get_if<SerPtr>(&v)) *p = copyPtr(*p);
			else if (auto* pv = std::get_if<SerPtrVec>(&v))
				for (auto& p : *pv)
					p = copyPtr(p);
			a->set(*dst, std::move(v));
		}
		dst->postLoad("");
		return dst;
	}
}
SerPtr Serializable::clone() const {
	std::map<const Serializable*, SerPtr> seen;
	return cloneRec(*this, seen);
}

}  // namespace yade
