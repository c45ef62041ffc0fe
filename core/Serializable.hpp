// Attribute reflection: every class states its attributes once, in YADE_CLASS_BASE_DOC_ATTRS. That one
// list declares the C++ members with their defaults and fills the class's ClassInfo, which drives the
// Python properties and keyword constructors, dict()/updateAttrs(), saving and loading, repr and docs.
#pragma once

#include "core/Exceptions.hpp"
#include "lib/base/Math.hpp"

#include <boost/preprocessor/punctuation/remove_parens.hpp>
#include <boost/preprocessor/seq/for_each.hpp>
#include <boost/preprocessor/stringize.hpp>
#include <boost/preprocessor/tuple/elem.hpp>
#include <functional>
#include <memory>
#include <string>
#include <typeindex>
#include <variant>
#include <vector>

namespace yade {

class Serializable;
struct ClassInfo;
using SerPtr    = std::shared_ptr<Serializable>;
using SerPtrVec = std::vector<SerPtr>;

// Attribute flags, as the documentation names them.
namespace Attr {
	enum : unsigned {
		noSave          = 1,  // not written when saving
		readonly        = 2,  // read-only from Python
		hidden          = 4,  // not exposed to Python at all
		triggerPostLoad = 8,  // setting it from Python calls postLoad()
		noDict          = 16, // left out of dict() (derived values)
		isStatic        = 32, // one value for the class (YADE_CLASS_BASE_DOC_STATICATTRS): set on the class or on any instance,
		                      // seen by all; still saved with each instance, and set from it when loaded
	};
}

// Every type an attribute may have. The index of a type in this list is the attribute's type tag.
using AttrValue = std::variant<bool, int, long long, Real, std::string, Vector2r, Vector2i, Vector3r, Vector3i, Vector6r, Vector6i,
                               Matrix3r, Matrix6r, Quaternionr, AlignedBox3r, std::vector<int>, std::vector<Real>, std::vector<Vector3r>,
                               std::vector<std::string>, SerPtr, SerPtrVec>;

template <class T, class V> struct VariantIndex;
template <class T, class... Ts> struct VariantIndex<T, std::variant<T, Ts...>> : std::integral_constant<size_t, 0> { };
template <class T, class U, class... Ts>
struct VariantIndex<T, std::variant<U, Ts...>> : std::integral_constant<size_t, 1 + VariantIndex<T, std::variant<Ts...>>::value> { };

struct AttrInfo {
	std::string                                      name, doc, defaultText, cppType;
	unsigned                                         flags = 0;
	size_t                                           type  = 0;       // index into AttrValue
	const ClassInfo*                                 ptrBase = nullptr;  // for pointers: the pointee's declared class
	std::function<AttrValue(const Serializable&)>    get;
	std::function<void(Serializable&, AttrValue&&)> set;
	bool has(unsigned f) const { return flags & f; }
};

struct ClassInfo {
	std::string                   name;
	const ClassInfo*              base = nullptr;
	std::string                   doc;
	std::function<SerPtr()>       factory;  // empty for abstract classes
	std::vector<AttrInfo>         attrs;    // own attributes only
	std::type_index               type;
	// dispatch index: classes of an indexable family (Shape, State, Material, Bound, IGeom, IPhys) get consecutive indices
	int                           classIndex = -1;
	const ClassInfo*              indexRoot  = nullptr;  // the family's root class
	ClassInfo(const char* n, const ClassInfo* b, const char* d, std::type_index t) : name(n), base(b), doc(d), type(t) { }

	bool                          isA(const ClassInfo& other) const;
	const AttrInfo*               findAttr(const std::string& name) const;  // also in bases
	std::vector<const AttrInfo*>  allAttrs() const;                         // bases first
	int                           depth() const { return base ? base->depth() + 1 : 0; }

	// used by the declaration macro
	template <class C, class T> void addAttr(T C::*member, const char* name, unsigned flags, const char* doc, const char* defaultText);
	template <class T> void           addStaticAttr(T* var, const char* name, unsigned flags, const char* doc, const char* defaultText);
	template <class C, class T> void addPtrAttr(std::shared_ptr<T> C::*member, const char* name, unsigned flags, const char* doc);
	template <class C, class T> void addPtrVecAttr(std::vector<std::shared_ptr<T>> C::*member, const char* name, unsigned flags, const char* doc);
};

// All classes by name; filled at start-up by YADE_PLUGIN.
namespace ClassRegistry {
	void                          add(ClassInfo& ci);
	const ClassInfo*              find(const std::string& name);  // nullptr if unknown
	const ClassInfo&              get(const std::string& name);   // throws TypeError
	std::vector<const ClassInfo*> all();                          // sorted so that bases precede derived classes
	SerPtr                        create(const std::string& name);
	void                          finalize();  // assigns dispatch indices; cheap when nothing changed
}

class Serializable {
public:
	virtual ~Serializable() = default;
	static ClassInfo&        staticClassInfo();
	virtual const ClassInfo& classInfo() const { return staticClassInfo(); }
	const std::string&       getClassName() const { return classInfo().name; }
	// called after loading from a file, and after setting a triggerPostLoad attribute (with that attribute's name)
	virtual void             postLoad(const std::string& /*attrName*/) { }
	// generic access by name (throws AttributeError for an unknown name)
	AttrValue                getAttr(const std::string& name) const;
	void                     setAttr(const std::string& name, AttrValue v);
	// a deep copy through the attributes (shared sub-objects are shared in the copy as well)
	SerPtr                   clone() const;
};

// ---------- conversion between a member's type and AttrValue ----------
template <class T> struct AttrConv {
	// types held in the variant as they are
	static constexpr size_t tag = VariantIndex<T, AttrValue>::value;
	static AttrValue        to(const T& v) { return AttrValue(std::in_place_index<tag>, v); }
	static void             from(T& dst, AttrValue&& v) { dst = std::move(std::get<tag>(v)); }
};
// narrower integer and flag types go through int / long long
#define YADE_ATTR_CONV_VIA(T, Via)                                                                                                         \
	template <> struct AttrConv<T> {                                                                                                   \
		static constexpr size_t tag = VariantIndex<Via, AttrValue>::value;                                                        \
		static AttrValue        to(const T& v) { return AttrValue(std::in_place_index<tag>, static_cast<Via>(v)); }              \
		static void             from(T& dst, AttrValue&& v) { dst = static_cast<T>(std::get<tag>(v)); }                          \
	};
YADE_ATTR_CONV_VIA(unsigned, long long)
YADE_ATTR_CONV_VIA(long, long long)
YADE_ATTR_CONV_VIA(short, int)
YADE_ATTR_CONV_VIA(unsigned short, int)
YADE_ATTR_CONV_VIA(unsigned long, long long)

const char* attrTypeName(size_t tag);  // C++-ish name of a type tag, for docs and messages

template <class C, class T> void ClassInfo::addAttr(T C::*member, const char* n, unsigned f, const char* d, const char* def) {
	AttrInfo a;
	a.name        = n;
	a.doc         = d;
	a.defaultText = def;
	a.flags       = f;
	a.type        = AttrConv<T>::tag;
	a.cppType     = attrTypeName(a.type);
	a.get         = [member](const Serializable& s) { return AttrConv<T>::to(static_cast<const C&>(s).*member); };
	a.set         = [member](Serializable& s, AttrValue&& v) { AttrConv<T>::from(static_cast<C&>(s).*member, std::move(v)); };
	attrs.push_back(std::move(a));
}

// a static attribute: the getter and setter ignore the object they are given
template <class T> void ClassInfo::addStaticAttr(T* var, const char* n, unsigned f, const char* d, const char* def) {
	AttrInfo a;
	a.name        = n;
	a.doc         = d;
	a.defaultText = def;
	a.flags       = f | Attr::isStatic;
	a.type        = AttrConv<T>::tag;
	a.cppType     = attrTypeName(a.type);
	a.get         = [var](const Serializable&) { return AttrConv<T>::to(*var); };
	a.set         = [var](Serializable&, AttrValue&& v) { AttrConv<T>::from(*var, std::move(v)); };
	attrs.push_back(std::move(a));
}

// the common part of a pointer attribute's description
template <class T> AttrInfo pointerAttr(const char* n, unsigned f, const char* d, const char* def, size_t type, const char* cppPrefix, const char* cppSuffix) {
	AttrInfo a;
	a.name        = n;
	a.doc         = d;
	a.defaultText = def;
	a.flags       = f;
	a.type        = type;
	a.ptrBase     = &T::staticClassInfo();
	a.cppType     = std::string(cppPrefix) + a.ptrBase->name + cppSuffix;
	return a;
}
// a Serializable pointer cast to T, or TypeError naming the attribute (`what`) when it is of another class
template <class T> std::shared_ptr<T> castAttrPtr(const SerPtr& p, const std::string& what) {
	auto t = std::dynamic_pointer_cast<T>(p);
	if (p && !t) throw TypeError(what + " must be a " + T::staticClassInfo().name + " (or a class derived from it), not " + p->getClassName() + ".");
	return t;
}

template <class C, class T> void ClassInfo::addPtrAttr(std::shared_ptr<T> C::*member, const char* n, unsigned f, const char* d) {
	AttrInfo a = pointerAttr<T>(n, f, d, "", VariantIndex<SerPtr, AttrValue>::value, "shared_ptr<", ">");
	a.get      = [member](const Serializable& s) { return AttrValue(SerPtr(static_cast<const C&>(s).*member)); };
	std::string nm(n);
	a.set = [member, nm](Serializable& s, AttrValue&& v) { static_cast<C&>(s).*member = castAttrPtr<T>(std::get<SerPtr>(v), nm); };
	attrs.push_back(std::move(a));
}

template <class C, class T> void ClassInfo::addPtrVecAttr(std::vector<std::shared_ptr<T>> C::*member, const char* n, unsigned f, const char* d) {
	AttrInfo a = pointerAttr<T>(n, f, d, "[]", VariantIndex<SerPtrVec, AttrValue>::value, "vector<shared_ptr<", ">>");
	a.get      = [member](const Serializable& s) {
                auto&     src = static_cast<const C&>(s).*member;
                SerPtrVec out(src.begin(), src.end());
                return AttrValue(std::move(out));
	};
	std::string nm(n);
	a.set = [member, nm](Serializable& s, AttrValue&& v) {
		auto&                           src = std::get<SerPtrVec>(v);
		std::vector<std::shared_ptr<T>> out;
		out.reserve(src.size());
		for (size_t i = 0; i < src.size(); i++)
			out.push_back(castAttrPtr<T>(src[i], nm + "[" + std::to_string(i) + "]"));
		static_cast<C&>(s).*member = std::move(out);
	};
	attrs.push_back(std::move(a));
}

// Which registration call an attribute needs, picked from its C++ type.
template <class T> struct AttrKind {
	template <class C> static void add(ClassInfo& ci, T C::*m, const char* n, unsigned f, const char* d, const char* def) { ci.addAttr(m, n, f, d, def); }
};
template <class T> struct AttrKind<std::shared_ptr<T>> {
	template <class C> static void add(ClassInfo& ci, std::shared_ptr<T> C::*m, const char* n, unsigned f, const char* d, const char*) {
		ci.addPtrAttr(m, n, f, d);
	}
};
template <class T> struct AttrKind<std::vector<std::shared_ptr<T>>> {
	template <class C>
	static void add(ClassInfo& ci, std::vector<std::shared_ptr<T>> C::*m, const char* n, unsigned f, const char* d, const char*) {
		ci.addPtrVecAttr(m, n, f, d);
	}
};

}  // namespace yade

// ---------- the declaration macro ----------
#define YADE_STRINGIZE2_(...) #__VA_ARGS__
#define YADE_STRINGIZE_(...) YADE_STRINGIZE2_(__VA_ARGS__)
// attribute tuple: (type, name, default, flags, "doc"); a default containing commas goes in parentheses.
#define YADE_ATTR_MEMBER_(r, data, a) BOOST_PP_TUPLE_ELEM(5, 0, a) BOOST_PP_TUPLE_ELEM(5, 1, a) {BOOST_PP_REMOVE_PARENS(BOOST_PP_TUPLE_ELEM(5, 2, a))};
#define YADE_ATTR_REGISTER_(r, Klass, a)                                                                                                   \
	::yade::AttrKind<BOOST_PP_TUPLE_ELEM(5, 0, a)>::add(ci, &Klass::BOOST_PP_TUPLE_ELEM(5, 1, a), BOOST_PP_STRINGIZE(BOOST_PP_TUPLE_ELEM(5, 1, a)), \
	                                                     BOOST_PP_TUPLE_ELEM(5, 3, a), BOOST_PP_TUPLE_ELEM(5, 4, a),                            \
	                                                     YADE_STRINGIZE_(BOOST_PP_REMOVE_PARENS(BOOST_PP_TUPLE_ELEM(5, 2, a))));

#define YADE_CLASS_COMMON_(Klass, Base)                                                                                                    \
public:                                                                                                                                    \
	using BaseClass = Base;                                                                                                            \
	static ::yade::ClassInfo&        staticClassInfo();                                                                                 \
	const ::yade::ClassInfo&         classInfo() const override { return staticClassInfo(); }                                          \
	static void                      yadeDescribe(::yade::ClassInfo& ci);

// A class with attributes. Put in the public part of the class body.
#define YADE_CLASS_BASE_DOC_ATTRS(Klass, Base, docString, attrSeq)                                                                         \
	YADE_CLASS_COMMON_(Klass, Base)                                                                                                    \
	static const char* yadeDoc() { return docString; }                                                                                  \
	static void        yadeDescribeAttrs(::yade::ClassInfo& ci) { BOOST_PP_SEQ_FOR_EACH(YADE_ATTR_REGISTER_, Klass, attrSeq) }         \
	BOOST_PP_SEQ_FOR_EACH(YADE_ATTR_MEMBER_, ~, attrSeq)

// A class whose attributes are all static (one value for the class, as the original's renderer settings): put in the
// public part of the class body; the members are `static inline`. Types as for YADE_CLASS_BASE_DOC_ATTRS, no pointers.
#define YADE_STATIC_ATTR_MEMBER_(r, data, a) \
	static inline BOOST_PP_TUPLE_ELEM(5, 0, a) BOOST_PP_TUPLE_ELEM(5, 1, a) {BOOST_PP_REMOVE_PARENS(BOOST_PP_TUPLE_ELEM(5, 2, a))};
#define YADE_STATIC_ATTR_REGISTER_(r, Klass, a)                                                                                            \
	ci.addStaticAttr(&Klass::BOOST_PP_TUPLE_ELEM(5, 1, a), BOOST_PP_STRINGIZE(BOOST_PP_TUPLE_ELEM(5, 1, a)), BOOST_PP_TUPLE_ELEM(5, 3, a), \
	                 BOOST_PP_TUPLE_ELEM(5, 4, a), YADE_STRINGIZE_(BOOST_PP_REMOVE_PARENS(BOOST_PP_TUPLE_ELEM(5, 2, a))));
#define YADE_CLASS_BASE_DOC_STATICATTRS(Klass, Base, docString, attrSeq)                                                                   \
	YADE_CLASS_COMMON_(Klass, Base)                                                                                                    \
	static const char* yadeDoc() { return docString; }                                                                                  \
	static void        yadeDescribeAttrs(::yade::ClassInfo& ci) { BOOST_PP_SEQ_FOR_EACH(YADE_STATIC_ATTR_REGISTER_, Klass, attrSeq) }  \
	BOOST_PP_SEQ_FOR_EACH(YADE_STATIC_ATTR_MEMBER_, ~, attrSeq)

#define YADE_CLASS_BASE_DOC(Klass, Base, docString)                                                                                        \
	YADE_CLASS_COMMON_(Klass, Base)                                                                                                    \
	static const char* yadeDoc() { return docString; }                                                                                  \
	static void        yadeDescribeAttrs(::yade::ClassInfo&) { }

// In a .cpp: defines the class's ClassInfo and registers it. YADE_PLUGIN for concrete classes, YADE_ABSTRACT for abstract ones.
#define YADE_CLASSINFO_(Klass, factoryExpr)                                                                                                \
	::yade::ClassInfo& Klass::staticClassInfo() {                                                                                      \
		static ::yade::ClassInfo* ci = [] {                                                                                        \
			auto* c = new ::yade::ClassInfo(#Klass, &Klass::BaseClass::staticClassInfo(), Klass::yadeDoc(), typeid(Klass));   \
			c->factory = factoryExpr;                                                                                          \
			Klass::yadeDescribe(*c);                                                                                           \
			return c;                                                                                                          \
		}();                                                                                                                       \
		return *ci;                                                                                                                \
	}                                                                                                                                  \
	namespace {                                                                                                                        \
		struct Klass##_registrar {                                                                                                 \
			Klass##_registrar() { ::yade::ClassRegistry::add(Klass::staticClassInfo()); }                                      \
		} Klass##_registrar_instance;                                                                                              \
	}
#define YADE_DESCRIBE_(Klass) \
	void Klass::yadeDescribe(::yade::ClassInfo& ci) { yadeDescribeAttrs(ci); }
#define YADE_PLUGIN(Klass) YADE_CLASSINFO_(Klass, []() -> ::yade::SerPtr { return std::make_shared<Klass>(); }) YADE_DESCRIBE_(Klass)
#define YADE_ABSTRACT(Klass) YADE_CLASSINFO_(Klass, nullptr) YADE_DESCRIBE_(Klass)
// A concrete class that defines Klass::yadeDescribe itself (to adjust its attributes after yadeDescribeAttrs).
#define YADE_PLUGIN_CUSTOM(Klass) YADE_CLASSINFO_(Klass, []() -> ::yade::SerPtr { return std::make_shared<Klass>(); })
