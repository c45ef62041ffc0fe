#include "py/pySerializable.hpp"
#include "core/Body.hpp"
#include "core/Kinematics.hpp"

#include <cstdio>
#include <map>
#include <unordered_map>

namespace yade { namespace py {

namespace {
	struct PySer {
		PyObject_HEAD SerPtr ptr;
	};

	std::unordered_map<const ClassInfo*, PyTypeObject*>& typeOfClass() {
		static std::unordered_map<const ClassInfo*, PyTypeObject*> m;
		return m;
	}
	std::unordered_map<PyTypeObject*, const ClassInfo*>& classOfType() {
		static std::unordered_map<PyTypeObject*, const ClassInfo*> m;
		return m;
	}
	PyTypeObject SerializableType = { PyVarObject_HEAD_INIT(nullptr, 0) };

	const ClassInfo* classInfoOfType(PyTypeObject* t) {
		for (; t; t = t->tp_base) {
			auto it = classOfType().find(t);
			if (it != classOfType().end()) return it->second;
		}
		return nullptr;
	}
	bool isSer(PyObject* o) { return PyObject_TypeCheck(o, &SerializableType); }
	Serializable& self(PyObject* o) {
		auto* s = reinterpret_cast<PySer*>(o);
		if (!s->ptr) throw std::runtime_error("Uninitialized object.");
		return *s->ptr;
	}

	PyObject* ser_new(PyTypeObject* type, PyObject*, PyObject*) {
		const ClassInfo* ci = classInfoOfType(type);
		if (!ci) {
			PyErr_SetString(PyExc_TypeError, "Not a yade class.");
			return nullptr;
		}
		if (!ci->factory) {
			PyErr_Format(PyExc_TypeError, "Class %s is abstract and cannot be instantiated.", ci->name.c_str());
			return nullptr;
		}
		PyObject* o = type->tp_alloc(type, 0);
		if (!o) return nullptr;
		new (&reinterpret_cast<PySer*>(o)->ptr) SerPtr();
		try {
			reinterpret_cast<PySer*>(o)->ptr = ci->factory();
		} catch (...) {
			Py_DECREF(o);
			setPythonErrorFromCpp();
			return nullptr;
		}
		return o;
	}
	void ser_dealloc(PyObject* o) {
		reinterpret_cast<PySer*>(o)->ptr.~SerPtr();
		Py_TYPE(o)->tp_free(o);
	}
	int ser_init(PyObject* o, PyObject* args, PyObject* kw) {
		if (args && PyTuple_Size(args) > 0) {
			PyErr_Format(PyExc_TypeError, "%s takes only keyword arguments (attribute=value), %zd positional given.",
			             Py_TYPE(o)->tp_name, PyTuple_Size(args));
			return -1;
		}
		if (!kw) return 0;
		PyObject * key, *val;
		Py_ssize_t pos = 0;
		while (PyDict_Next(kw, &pos, &key, &val))
			// through the type's descriptors, so that Python-level properties (aliases such as Body.mask) work too
			if (PyObject_SetAttr(o, key, val) < 0) return -1;
		return 0;
	}
	PyObject* ser_repr(PyObject* o) {
		char buf[64];
		std::snprintf(buf, sizeof(buf), "%p", (void*)reinterpret_cast<PySer*>(o)->ptr.get());
		return PyUnicode_FromFormat("<%s instance at %s>", Py_TYPE(o)->tp_name, buf);
	}
	PyObject* ser_richcompare(PyObject* a, PyObject* b, int op) {
		if ((op != Py_EQ && op != Py_NE) || !isSer(a) || !isSer(b)) Py_RETURN_NOTIMPLEMENTED;
		bool eq = reinterpret_cast<PySer*>(a)->ptr.get() == reinterpret_cast<PySer*>(b)->ptr.get();
		if ((op == Py_EQ) == eq) Py_RETURN_TRUE;
		Py_RETURN_FALSE;
	}
	Py_hash_t ser_hash(PyObject* o) { return Py_hash_t(reinterpret_cast<uintptr_t>(reinterpret_cast<PySer*>(o)->ptr.get()) >> 4); }

	bp::dict toDict(const Serializable& s, bool all) {
		bp::dict d;
		for (const AttrInfo* a : s.classInfo().allAttrs()) {
			if (a->has(Attr::hidden) || a->has(Attr::noDict)) continue;
			if (!all && a->has(Attr::noSave)) continue;
			d[a->name] = attrToPython(a->get(s));
		}
		return d;
	}
	void updateAttrs(PyObject* o, PyObject* d, bool existingOnly) {
		bp::dict dd(bp::handle<>(bp::borrowed(d)));
		bp::list items = dd.items();
		for (int i = 0; i < bp::len(items); i++) {
			bp::object k = items[i][0], v = items[i][1];
			if (existingOnly && !PyObject_HasAttr(o, k.ptr())) continue;
			if (PyObject_SetAttr(o, k.ptr(), v.ptr()) < 0) bp::throw_error_already_set();
		}
	}

	PyObject* m_dict(PyObject* o, PyObject*) {
		try {
			SceneAccess access;
			return bp::incref(toDict(self(o), true).ptr());
		} catch (...) {
			setPythonErrorFromCpp();
			return nullptr;
		}
	}
	PyObject* m_updateAttrs(PyObject* o, PyObject* d) {
		try {
			SceneAccess access;
			if (!PyDict_Check(d)) throw TypeError("updateAttrs takes a dict.");
			updateAttrs(o, d, false);
			Py_RETURN_NONE;
		} catch (...) {
			setPythonErrorFromCpp();
			return nullptr;
		}
	}
	PyObject* m_updateExistingAttrs(PyObject* o, PyObject* d) {
		try {
			SceneAccess access;
			if (!PyDict_Check(d)) throw TypeError("updateExistingAttrs takes a dict.");
			updateAttrs(o, d, true);
			Py_RETURN_NONE;
		} catch (...) {
			setPythonErrorFromCpp();
			return nullptr;
		}
	}
	PyObject* m_clone(PyObject* o, PyObject*) {
		try {
			SceneAccess access;
			return toPython(self(o).clone());
		} catch (...) {
			setPythonErrorFromCpp();
			return nullptr;
		}
	}
	// pickling: (class, (), state) with the saved attributes; sub-objects are pickled by value
	PyObject* m_reduce(PyObject* o, PyObject*) {
		try {
			SceneAccess access;
			bp::dict   st = toDict(self(o), false);
			bp::object cls(bp::handle<>(bp::borrowed((PyObject*)Py_TYPE(o))));
			return bp::incref(bp::make_tuple(cls, bp::tuple(), st).ptr());
		} catch (...) {
			setPythonErrorFromCpp();
			return nullptr;
		}
	}
	PyObject* m_setstate(PyObject* o, PyObject* d) {
		try {
			SceneAccess access;
			if (!PyDict_Check(d)) throw TypeError("__setstate__ takes a dict.");
			Serializable& s = self(o);
			bp::dict      dd(bp::handle<>(bp::borrowed(d)));
			bp::list      items = dd.items();
			for (int i = 0; i < bp::len(items); i++) {
				std::string     k = bp::extract<std::string>(items[i][0]);
				const AttrInfo* a = s.classInfo().findAttr(k);
				// (hidden attributes are never pickled: they are internal, such as an interaction's index)
				if (!a || a->has(Attr::hidden)) throw AttributeError("'" + s.getClassName() + "' object has no attribute '" + k + "'");
				a->set(s, attrFromPython(bp::object(items[i][1]).ptr(), *a, s.getClassName() + "." + k));
			}
			SphereKinematics::bump();
			s.postLoad("");
			Py_RETURN_NONE;
		} catch (...) {
			setPythonErrorFromCpp();
			return nullptr;
		}
	}
	PyObject* g_name(PyObject* o, void*) { return PyUnicode_FromString(self(o).getClassName().c_str()); }

	PyMethodDef serMethods[] = {
		{ "dict", m_dict, METH_NOARGS, "Return dictionary of attributes." },
		{ "updateAttrs", m_updateAttrs, METH_O, "Update object attributes from given dictionary" },
		{ "updateExistingAttrs", m_updateExistingAttrs, METH_O, "Update object attributes from given dictionary, skipping those that the object does not have" },
		{ "clone", m_clone, METH_NOARGS, "Return a deep copy of this object (sub-objects shared inside it stay shared in the copy)." },
		{ "__reduce__", m_reduce, METH_NOARGS, "Pickling support." },
		{ "__setstate__", m_setstate, METH_O, "Pickling support." },
		{ nullptr, nullptr, 0, nullptr },
	};
	PyGetSetDef serGetSet[] = {
		{ "name", g_name, nullptr, "Name of the class of this object.", nullptr },
		{ nullptr, nullptr, nullptr, nullptr, nullptr },
	};

	// attribute descriptors
	PyObject* attr_get(PyObject* o, void* closure) {
		auto* a = static_cast<const AttrInfo*>(closure);
		try {
			SceneAccess access;
			return bp::incref(attrToPython(a->get(self(o))).ptr());
		} catch (...) {
			setPythonErrorFromCpp();
			return nullptr;
		}
	}
	int attr_set(PyObject* o, PyObject* v, void* closure) {
		auto* a = static_cast<const AttrInfo*>(closure);
		try {
			SceneAccess   access;
			Serializable& s = self(o);
			if (!v) throw TypeError("Cannot delete attribute " + a->name + ".");
			if (a->has(Attr::readonly)) throw AttributeError(s.getClassName() + "." + a->name + " is read-only.");
			AttrValue nv = attrFromPython(v, *a, s.getClassName() + "." + a->name);
			// (whatever the object: it may be a body's state or shape, which the scene's SphereKinematics copy)
			SphereKinematics::bump();
			if (dynamic_cast<Shape*>(&s)) Shape::edits++;  // (a radius, a facet's vertices: the bounds are stale)
			if (!a->has(Attr::triggerPostLoad)) {
				a->set(s, std::move(nv));
				return 0;
			}
			// postLoad may refuse the value (an exception): the attribute keeps its previous one
			AttrValue old = a->get(s);
			a->set(s, std::move(nv));
			try {
				s.postLoad(a->name);
			} catch (...) {
				a->set(s, std::move(old));
				throw;
			}
			return 0;
		} catch (...) {
			setPythonErrorFromCpp();
			return -1;
		}
	}

	std::string attrDoc(const AttrInfo& a) {
		std::string d = a.doc;
		d += "\n\n:ydefault:`" + a.defaultText + "`\n:yattrtype:`" + a.cppType + "`";
		if (a.has(Attr::readonly)) d += "\n:yattrflags: readonly";
		if (a.has(Attr::isStatic)) d += "\n:yattrflags: static";
		return d;
	}

	// Static attributes (Attr::isStatic): one value for the class. On an instance they are read and set through their
	// descriptor (static_attr_get/set, which ignore the object); on the class, the metaclass (SerializableMetaType)
	// reads the value instead of returning the descriptor, and sets it instead of replacing the descriptor.
	Serializable& staticDummy() {
		static Serializable d;  // (the static attributes' getters and setters ignore the object they are given)
		return d;
	}
	PyObject* static_attr_get(PyObject*, void* closure) {
		auto* a = static_cast<const AttrInfo*>(closure);
		try {
			SceneAccess access;
			return bp::incref(attrToPython(a->get(staticDummy())).ptr());
		} catch (...) {
			setPythonErrorFromCpp();
			return nullptr;
		}
	}
	int static_attr_set(PyObject*, PyObject* v, void* closure) {
		auto* a = static_cast<const AttrInfo*>(closure);
		try {
			SceneAccess access;
			if (!v) throw TypeError("Cannot delete attribute " + a->name + ".");
			if (a->has(Attr::readonly)) throw AttributeError(a->name + " is read-only.");
			a->set(staticDummy(), attrFromPython(v, *a, a->name));
			return 0;
		} catch (...) {
			setPythonErrorFromCpp();
			return -1;
		}
	}
	const AttrInfo* staticAttrOfDescr(PyObject* d) {
		if (!d || Py_TYPE(d) != &PyGetSetDescr_Type) return nullptr;
		PyGetSetDef* def = reinterpret_cast<PyGetSetDescrObject*>(d)->d_getset;
		return def->get == static_attr_get ? static_cast<const AttrInfo*>(def->closure) : nullptr;
	}
	// the static attribute `name` of the class (looked up in its bases too), or nullptr
	const AttrInfo* staticAttrOfType(PyTypeObject* t, PyObject* name) {
		PyObject* mro = t->tp_mro;
		if (!mro || !PyTuple_Check(mro)) return nullptr;
		for (Py_ssize_t i = 0; i < PyTuple_GET_SIZE(mro); i++) {
			PyObject* dict = reinterpret_cast<PyTypeObject*>(PyTuple_GET_ITEM(mro, i))->tp_dict;
			if (!dict) continue;
			PyObject* d = PyDict_GetItemWithError(dict, name);  // borrowed
			if (d) return staticAttrOfDescr(d);
			if (PyErr_Occurred()) PyErr_Clear();
		}
		return nullptr;
	}
	PyObject* meta_getattro(PyObject* type, PyObject* name) {
		PyObject* r = PyType_Type.tp_getattro(type, name);
		const AttrInfo* a = staticAttrOfDescr(r);
		if (!a) return r;
		Py_DECREF(r);
		return static_attr_get(nullptr, const_cast<AttrInfo*>(a));
	}
	int meta_setattro(PyObject* type, PyObject* name, PyObject* v) {
		if (PyUnicode_Check(name))
			if (const AttrInfo* a = staticAttrOfType(reinterpret_cast<PyTypeObject*>(type), name)) return static_attr_set(nullptr, v, const_cast<AttrInfo*>(a));
		return PyType_Type.tp_setattro(type, name, v);
	}
	PyTypeObject SerializableMetaType = { PyVarObject_HEAD_INIT(nullptr, 0) };

	template <class T> bp::list listOf(const std::vector<T>& v) {
		bp::list l;
		for (const T& x : v)
			l.append(x);
		return l;
	}

	std::string typeNameOf(PyObject* o) { return Py_TYPE(o)->tp_name; }

	template <class T> T extractOr(PyObject* o, const std::string& what, const char* expected) {
		bp::extract<T> e(o);
		if (!e.check()) throw TypeError(what + ": expected " + expected + ", got " + typeNameOf(o) + ".");
		return e();
	}
	template <class T> std::vector<T> seqOf(PyObject* o, const std::string& what, const char* expected, T (*one)(PyObject*, const std::string&)) {
		if (!PySequence_Check(o) || PyUnicode_Check(o)) throw TypeError(what + ": expected a sequence of " + expected + ", got " + typeNameOf(o) + ".");
		std::vector<T> r;
		Py_ssize_t     n = PySequence_Size(o);
		for (Py_ssize_t i = 0; i < n; i++) {
			bp::object it(bp::handle<>(PySequence_GetItem(o, i)));
			r.push_back(one(it.ptr(), what + "[" + std::to_string(i) + "]"));
		}
		return r;
	}
	long long toInt(PyObject* o, const std::string& what) {
		if (PyFloat_Check(o)) throw TypeError(what + ": expected int, got float.");
		PyObject* idx = PyNumber_Index(o);
		if (!idx) {
			PyErr_Clear();
			throw TypeError(what + ": expected int, got " + typeNameOf(o) + ".");
		}
		int       overflow = 0;
		long long v        = PyLong_AsLongLongAndOverflow(idx, &overflow);
		Py_DECREF(idx);
		if (overflow) throw ValueError(what + ": integer out of range.");
		return v;
	}
	int toInt32(PyObject* o, const std::string& what) {
		long long v = toInt(o, what);
		if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min()) throw ValueError(what + ": integer out of range.");
		return int(v);
	}
	Real toReal(PyObject* o, const std::string& what) {
		if (PyUnicode_Check(o) || PyBytes_Check(o) || o == Py_None) throw TypeError(what + ": expected a number, got " + typeNameOf(o) + ".");
		double d = PyFloat_AsDouble(o);
		if (d == -1 && PyErr_Occurred()) {
			PyErr_Clear();
			throw TypeError(what + ": expected a number, got " + typeNameOf(o) + ".");
		}
		return Real(d);
	}
	std::string toStr(PyObject* o, const std::string& what) {
		if (!PyUnicode_Check(o)) throw TypeError(what + ": expected str, got " + typeNameOf(o) + ".");
		return PyUnicode_AsUTF8(o);
	}
	Vector3r toVec3(PyObject* o, const std::string& what) { return extractOr<Vector3r>(o, what, "Vector3"); }
}  // namespace

void setPythonErrorFromCpp() {
	try {
		throw;
	} catch (bp::error_already_set&) {
		// Python error already set
	} catch (TypeError& e) {
		PyErr_SetString(PyExc_TypeError, e.what());
	} catch (KeyError& e) {
		PyErr_SetString(PyExc_KeyError, e.what());
	} catch (AttributeError& e) {
		PyErr_SetString(PyExc_AttributeError, e.what());
	} catch (IOError& e) {
		PyErr_SetString(PyExc_IOError, e.what());
	} catch (std::out_of_range& e) {
		PyErr_SetString(PyExc_IndexError, e.what());
	} catch (std::invalid_argument& e) {
		PyErr_SetString(PyExc_ValueError, e.what());
	} catch (std::bad_alloc& e) {
		PyErr_SetString(PyExc_MemoryError, e.what());
	} catch (std::exception& e) {
		PyErr_SetString(PyExc_RuntimeError, e.what());
	} catch (...) {
		PyErr_SetString(PyExc_RuntimeError, "unknown C++ exception");
	}
}

PyObject* toPython(const SerPtr& p) {
	if (!p) Py_RETURN_NONE;
	const ClassInfo* ci = &p->classInfo();
	PyTypeObject*    t  = nullptr;
	for (; ci && !t; ci = ci->base) {
		auto it = typeOfClass().find(ci);
		if (it != typeOfClass().end()) t = it->second;
	}
	if (!t) t = &SerializableType;
	PyObject* o = t->tp_alloc(t, 0);
	if (!o) bp::throw_error_already_set();
	new (&reinterpret_cast<PySer*>(o)->ptr) SerPtr(p);
	return o;
}

SerPtr fromPython(PyObject* o, const ClassInfo* base, const std::string& what) {
	if (o == Py_None) return SerPtr();
	if (!isSer(o)) throw TypeError(what + ": expected " + (base ? base->name : std::string("a yade object")) + ", got " + typeNameOf(o) + ".");
	const SerPtr& p = reinterpret_cast<PySer*>(o)->ptr;
	if (base && p && !p->classInfo().isA(*base))
		throw TypeError(what + ": expected " + base->name + " (or a class derived from it), got " + p->getClassName() + ".");
	return p;
}

void* lvalueFromPython(PyObject* o, const ClassInfo& ci) {
	if (!isSer(o)) return nullptr;
	const SerPtr& p = reinterpret_cast<PySer*>(o)->ptr;
	if (!p || !p->classInfo().isA(ci)) return nullptr;
	return p.get();
}

bp::object attrToPython(const AttrValue& v) {
	return std::visit(
	        [](const auto& x) -> bp::object {
		        using T = std::decay_t<decltype(x)>;
		        if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, int> || std::is_same_v<T, long long> || std::is_same_v<T, std::string>)
			        return bp::object(x);
		        else if constexpr (std::is_same_v<T, Real>)
			        return bp::object(static_cast<double>(x));
		        else if constexpr (std::is_same_v<T, std::vector<Real>>) {
			        bp::list l;
			        for (const Real& r : x)
				        l.append(static_cast<double>(r));
			        return std::move(l);
		        } else if constexpr (std::is_same_v<T, std::vector<int>> || std::is_same_v<T, std::vector<Vector3r>> || std::is_same_v<T, std::vector<std::string>>)
			        return listOf(x);
		        else if constexpr (std::is_same_v<T, SerPtr>)
			        return toObject(x);
		        else if constexpr (std::is_same_v<T, SerPtrVec>) {
			        bp::list l;
			        for (const SerPtr& p : x)
				        l.append(toObject(p));
			        return std::move(l);
		        } else
			        return bp::object(x);  // math types, through the minieigen converters
	        },
	        v);
}

AttrValue attrFromPython(PyObject* o, const AttrInfo& a, const std::string& what) {
	switch (a.type) {
		case VariantIndex<bool, AttrValue>::value:
			if (!PyBool_Check(o) && !PyLong_Check(o)) throw TypeError(what + ": expected bool, got " + typeNameOf(o) + ".");
			return AttrValue(bool(PyObject_IsTrue(o)));
		case VariantIndex<int, AttrValue>::value: return AttrValue(toInt32(o, what));
		case VariantIndex<long long, AttrValue>::value: return AttrValue(toInt(o, what));
		case VariantIndex<Real, AttrValue>::value: return AttrValue(toReal(o, what));
		case VariantIndex<std::string, AttrValue>::value: return AttrValue(toStr(o, what));
		case VariantIndex<Vector2r, AttrValue>::value: return AttrValue(extractOr<Vector2r>(o, what, "Vector2"));
		case VariantIndex<Vector2i, AttrValue>::value: return AttrValue(extractOr<Vector2i>(o, what, "Vector2i"));
		case VariantIndex<Vector3r, AttrValue>::value: return AttrValue(toVec3(o, what));
		case VariantIndex<Vector3i, AttrValue>::value: return AttrValue(extractOr<Vector3i>(o, what, "Vector3i"));
		case VariantIndex<Vector6r, AttrValue>::value: return AttrValue(extractOr<Vector6r>(o, what, "Vector6"));
		case VariantIndex<Vector6i, AttrValue>::value: return AttrValue(extractOr<Vector6i>(o, what, "Vector6i"));
		case VariantIndex<Matrix3r, AttrValue>::value: return AttrValue(extractOr<Matrix3r>(o, what, "Matrix3"));
		case VariantIndex<Matrix6r, AttrValue>::value: return AttrValue(extractOr<Matrix6r>(o, what, "Matrix6"));
		case VariantIndex<Quaternionr, AttrValue>::value: return AttrValue(extractOr<Quaternionr>(o, what, "Quaternion"));
		case VariantIndex<AlignedBox3r, AttrValue>::value: return AttrValue(extractOr<AlignedBox3r>(o, what, "AlignedBox3"));
		case VariantIndex<std::vector<int>, AttrValue>::value: return AttrValue(seqOf<int>(o, what, "int", &toInt32));
		case VariantIndex<std::vector<Real>, AttrValue>::value: return AttrValue(seqOf<Real>(o, what, "float", &toReal));
		case VariantIndex<std::vector<Vector3r>, AttrValue>::value: return AttrValue(seqOf<Vector3r>(o, what, "Vector3", &toVec3));
		case VariantIndex<std::vector<std::string>, AttrValue>::value: return AttrValue(seqOf<std::string>(o, what, "str", &toStr));
		case VariantIndex<SerPtr, AttrValue>::value:
			// a number where a MatchMaker is expected is a constant MatchMaker (documented converter)
			if (a.ptrBase && a.ptrBase->name == "MatchMaker" && (PyFloat_Check(o) || PyLong_Check(o)) && !PyBool_Check(o)) {
				SerPtr mm = ClassRegistry::create("MatchMaker");
				mm->setAttr("algo", AttrValue(std::string("val")));
				mm->setAttr("val", AttrValue(toReal(o, what)));
				return AttrValue(mm);
			}
			return AttrValue(fromPython(o, a.ptrBase, what));
		case VariantIndex<SerPtrVec, AttrValue>::value: {
			if (!PySequence_Check(o) || PyUnicode_Check(o) || isSer(o))
				throw TypeError(what + ": expected a sequence of " + a.ptrBase->name + ", got " + typeNameOf(o) + ".");
			SerPtrVec  r;
			Py_ssize_t n = PySequence_Size(o);
			for (Py_ssize_t i = 0; i < n; i++) {
				bp::object it(bp::handle<>(PySequence_GetItem(o, i)));
				r.push_back(fromPython(it.ptr(), a.ptrBase, what + "[" + std::to_string(i) + "]"));
			}
			return AttrValue(std::move(r));
		}
	}
	throw TypeError(what + ": unsupported attribute type.");
}

bp::object pyClass(const ClassInfo& ci) {
	auto it = typeOfClass().find(&ci);
	if (it == typeOfClass().end()) throw TypeError("Class " + ci.name + " has no Python class.");
	return bp::object(bp::handle<>(bp::borrowed((PyObject*)it->second)));
}

void addProperty(const std::string& cls, const char* name, bp::object getter, bp::object setter, const char* doc) {
	bp::object prop = bp::import("builtins").attr("property")(getter, setter, bp::object(), doc);
	bp::setattr(pyClass(cls), name, prop);
}
void addMethod(const std::string& cls, const char* name, bp::object fn) { bp::setattr(pyClass(cls), name, fn); }

void exposeSerializables(bp::object mod) {
	// the metaclass of every yade class (static attributes set and read on the class)
	SerializableMetaType.tp_name     = "yade.wrapper.SerializableMeta";
	SerializableMetaType.tp_base     = &PyType_Type;
	SerializableMetaType.tp_flags    = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE;
	SerializableMetaType.tp_doc      = "Metaclass of the yade classes: static attributes are read and set on the class itself.";
	SerializableMetaType.tp_getattro = meta_getattro;
	SerializableMetaType.tp_setattro = meta_setattro;
	if (PyType_Ready(&SerializableMetaType) < 0) bp::throw_error_already_set();
	Py_INCREF(&SerializableMetaType);
	Py_SET_TYPE(&SerializableType, &SerializableMetaType);
	SerializableType.tp_name        = "yade.wrapper.Serializable";
	SerializableType.tp_basicsize   = sizeof(PySer);
	SerializableType.tp_flags       = Py_TPFLAGS_DEFAULT | Py_TPFLAGS_BASETYPE;
	SerializableType.tp_doc         = Serializable::staticClassInfo().doc.c_str();
	SerializableType.tp_new         = ser_new;
	SerializableType.tp_init        = ser_init;
	SerializableType.tp_dealloc     = ser_dealloc;
	SerializableType.tp_repr        = ser_repr;
	SerializableType.tp_richcompare = ser_richcompare;
	SerializableType.tp_hash        = ser_hash;
	SerializableType.tp_methods     = serMethods;
	SerializableType.tp_getset      = serGetSet;
	if (PyType_Ready(&SerializableType) < 0) bp::throw_error_already_set();
	typeOfClass()[&Serializable::staticClassInfo()] = &SerializableType;
	classOfType()[&SerializableType]                = &Serializable::staticClassInfo();
	Py_INCREF(&SerializableType);
	bp::setattr(mod, "Serializable", bp::object(bp::handle<>(bp::borrowed((PyObject*)&SerializableType))));

	ClassRegistry::finalize();
	bp::object typeType(bp::handle<>(bp::borrowed((PyObject*)&SerializableMetaType)));
	std::string modName = bp::extract<std::string>(mod.attr("__name__"));
	for (const ClassInfo* ci : ClassRegistry::all()) {
		if (ci == &Serializable::staticClassInfo()) continue;
		bp::object base = pyClass(*ci->base);
		bp::dict   d;
		d["__slots__"] = bp::tuple();
		d["__module__"] = modName;
		d["__doc__"]    = ci->doc;
		bp::object cls  = typeType(ci->name, bp::make_tuple(base), d);
		auto*      t    = reinterpret_cast<PyTypeObject*>(cls.ptr());
		Py_INCREF(t);  // classes live as long as the program
		typeOfClass()[ci] = t;
		classOfType()[t]  = ci;
		for (const AttrInfo& a : ci->attrs) {
			if (a.has(Attr::hidden)) continue;
			bool  st  = a.has(Attr::isStatic);
			auto* def = new PyGetSetDef { a.name.c_str(), st ? static_attr_get : attr_get, st ? static_attr_set : attr_set, nullptr, const_cast<AttrInfo*>(&a) };
			auto  doc = new std::string(attrDoc(a));
			def->doc  = doc->c_str();
			bp::object descr(bp::handle<>(PyDescr_NewGetSet(t, def)));
			bp::setattr(cls, a.name.c_str(), descr);
		}
		bp::setattr(mod, ci->name.c_str(), cls);
	}
}

}}  // namespace yade::py
