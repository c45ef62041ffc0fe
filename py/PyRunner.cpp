// PyRunner: a periodic engine running a Python command in the __main__ namespace (lives with the binding,
// since it needs the interpreter).
#include "core/Omega.hpp"
#include "pkg/common/Engines.hpp"
#include "py/pySerializable.hpp"

#include <iostream>

namespace yade {

class PyRunner : public PeriodicEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(PyRunner, PeriodicEngine, "Execute a python command periodically, with defined (and adjustable) periodicity. See :yref:`PeriodicEngine` documentation for details.",
	        ((std::string, command, "", 0, "Command to be run by python interpreter. Not run if empty."))
	        ((bool, ignoreErrors, false, 0, "Debug only: set this value to true to tell PyRunner to ignore any errors encountered during command execution."))
	        ((bool, updateGlobals, true, 0, "Whether to update the global namespace of the command (__main__) with the variables it defines; the command always runs in __main__.")));
	void action() override;
	// (runs Python: attribute writes from Python mark the kinematics stale themselves)
	bool keepsKinematics() const override { return true; }
};
YADE_PLUGIN(PyRunner)

namespace py {
	std::string fetchPythonError() {
		PyObject *t, *v, *tb;
		PyErr_Fetch(&t, &v, &tb);
		if (!t) return "";
		PyErr_NormalizeException(&t, &v, &tb);
		std::string msg;
		PyObject*   mod = PyImport_ImportModule("traceback");
		if (mod) {
			PyObject* lines = PyObject_CallMethod(mod, "format_exception", "OOO", t, v ? v : Py_None, tb ? tb : Py_None);
			if (lines) {
				PyObject* empty  = PyUnicode_FromString("");
				PyObject* joined = PyUnicode_Join(empty, lines);
				if (joined) msg = PyUnicode_AsUTF8(joined);
				Py_XDECREF(joined);
				Py_XDECREF(empty);
				Py_DECREF(lines);
			}
			Py_DECREF(mod);
		}
		if (msg.empty() && v) {
			PyObject* s = PyObject_Str(v);
			if (s) msg = PyUnicode_AsUTF8(s);
			Py_XDECREF(s);
		}
		PyErr_Clear();
		Py_XDECREF(t);
		Py_XDECREF(v);
		Py_XDECREF(tb);
		return msg;
	}
}

namespace py {
	// runs a command in __main__ under the GIL: true if it ran, else the Python error's text in *msg and whether it was
	// SystemExit in *exit
	bool runInMain(const std::string& command, std::string* msg, bool* exit) {
		PyGILState_STATE gil = PyGILState_Ensure();
		PyObject*        d   = PyModule_GetDict(PyImport_AddModule("__main__"));
		PyObject*        r   = PyRun_String(command.c_str(), Py_file_input, d, d);
		if (r) {
			Py_DECREF(r);
			PyGILState_Release(gil);
			return true;
		}
		*exit = PyErr_ExceptionMatches(PyExc_SystemExit);
		*msg  = py::fetchPythonError();
		PyGILState_Release(gil);
		return false;
	}
	// what Omega::runPythonCommand does (the engines' doneHooks: PeriTriaxController, PeriIsoCompressor)
	void runPythonCommand(const std::string& command, const std::string& who) {
		std::string msg;
		bool        exit;
		if (!runInMain(command, &msg, &exit)) throw std::runtime_error(who + " '" + command + "' raised:\n" + msg);
	}
}

void PyRunner::action() {
	if (command.empty()) return;
	std::string msg;
	bool        exit;
	if (py::runInMain(command, &msg, &exit)) return;
	if (ignoreErrors && !exit) {
		std::cerr << "PyRunner: error in command '" << command << "' (ignored):\n" << msg;
		return;
	}
	throw std::runtime_error("PyRunner command '" + command + "' raised:\n" + msg);
}

}  // namespace yade
