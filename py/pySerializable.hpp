// The Python face of every reflected class: one C-level base type `Serializable`, and a Python class
// per ClassInfo, created at start-up from the registry, whose properties come from the attribute lists.
#pragma once

#include "core/Serializable.hpp"
#include "py/pyAccess.hpp"

#include <boost/python.hpp>

namespace yade { namespace py {
	namespace bp = boost::python;

	// new reference; None for a null pointer
	PyObject*  toPython(const SerPtr& p);
	inline bp::object toObject(const SerPtr& p) { return bp::object(bp::handle<>(toPython(p))); }
	// the C++ object behind a wrapped instance; None gives null; anything else raises TypeError naming `what`
	SerPtr     fromPython(PyObject* o, const ClassInfo* base, const std::string& what);
	bp::object attrToPython(const AttrValue& v);
	AttrValue  attrFromPython(PyObject* o, const AttrInfo& a, const std::string& what);
	// the Python class of a ClassInfo
	bp::object pyClass(const ClassInfo& ci);
	inline bp::object pyClass(const std::string& name) { return pyClass(ClassRegistry::get(name)); }
	// creates the classes in the module `mod`
	void       exposeSerializables(bp::object mod);
	// turns the active C++ exception into a Python error (for C-API entry points)
	void       setPythonErrorFromCpp();
	// adds a read-only or read-write property to a class
	void       addProperty(const std::string& cls, const char* name, bp::object getter, bp::object setter, const char* doc);
	void       addMethod(const std::string& cls, const char* name, bp::object fn);

	// Boost.Python converters so that functions may take `T&` or `shared_ptr<T>` and return `shared_ptr<T>`
	template <class T> struct SharedPtrToPython {
		static PyObject* convert(const std::shared_ptr<T>& p) { return toPython(std::static_pointer_cast<Serializable>(p)); }
	};
	void* lvalueFromPython(PyObject* o, const ClassInfo& ci);
	template <class T> struct SerConverters {
		static void* lvalue(PyObject* o) {
			void* s = lvalueFromPython(o, T::staticClassInfo());
			return s ? dynamic_cast<T*>(static_cast<Serializable*>(s)) : nullptr;
		}
		static void* convertible(PyObject* o) { return o == Py_None || lvalue(o) ? o : nullptr; }
		static void  construct(PyObject* o, bp::converter::rvalue_from_python_stage1_data* data) {
                        void* storage = ((bp::converter::rvalue_from_python_storage<std::shared_ptr<T>>*)data)->storage.bytes;
                        if (o == Py_None) new (storage) std::shared_ptr<T>();
                        else new (storage) std::shared_ptr<T>(std::dynamic_pointer_cast<T>(fromPython(o, &T::staticClassInfo(), "argument")));
                        data->convertible = storage;
		}
		static void reg() {
			bp::converter::registry::insert(&lvalue, bp::type_id<T>());
			bp::converter::registry::insert(&convertible, &construct, bp::type_id<std::shared_ptr<T>>());
			bp::to_python_converter<std::shared_ptr<T>, SharedPtrToPython<T>>();
		}
	};
}}  // namespace yade::py
