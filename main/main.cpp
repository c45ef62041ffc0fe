// The `yade` executable: embeds Debian's Python 3, puts the yade package on sys.path and hands the
// command line to yade.runtime.main(), which parses the options, runs the script and gives the prompt.
#include <Python.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <vector>

extern "C" PyObject* PyInit__yade();

static std::string exeDir() {
	char    buf[PATH_MAX];
	ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
	if (n <= 0) return ".";
	buf[n]        = 0;
	std::string p = buf;
	return p.substr(0, p.rfind('/'));
}

static int fail(PyStatus st, PyConfig* cfg) {
	PyConfig_Clear(cfg);
	if (PyStatus_IsExit(st)) return st.exitcode;
	Py_ExitStatusException(st);
	return 1;
}

int main(int argc, char** argv) {
	if (PyImport_AppendInittab("_yade", &PyInit__yade) == -1) {
		std::fprintf(stderr, "yade: could not register the built-in module\n");
		return 1;
	}
	PyConfig cfg;
	PyConfig_InitPythonConfig(&cfg);
	cfg.parse_argv        = 0;
	cfg.install_signal_handlers = 1;
	// the interpreter the build was made against (its stdlib, numpy, IPython), whatever python3 is first on PATH
	PyStatus st = PyConfig_SetBytesString(&cfg, &cfg.program_name, YADE_PYTHON_EXECUTABLE);
	if (PyStatus_Exception(st)) return fail(st, &cfg);
	st = PyConfig_SetBytesArgv(&cfg, argc, argv);
	if (PyStatus_Exception(st)) return fail(st, &cfg);
	st = Py_InitializeFromConfig(&cfg);
	if (PyStatus_Exception(st)) return fail(st, &cfg);
	PyConfig_Clear(&cfg);

	// the package sits in <prefix>/lib/yade/py, both in the build tree and when installed
	std::string pkg  = exeDir() + "/../lib/yade/py";
	std::string code = "import sys\nsys.path.insert(0, " + std::string("r'") + pkg + "')\n"
	                   "sys.argv[0] = " + "r'" + (argc > 0 ? argv[0] : "yade") + "'\n"
	                   "import yade.runtime\n"
	                   "_yadeExitStatus = yade.runtime.main(sys.argv)\n";
	PyObject* mainMod = PyImport_AddModule("__main__");
	PyObject* globals = PyModule_GetDict(mainMod);
	PyObject* r       = PyRun_String(code.c_str(), Py_file_input, globals, globals);
	int       status  = 0;
	if (!r) {
		if (PyErr_ExceptionMatches(PyExc_SystemExit)) {
			PyObject *t, *v, *tb;
			PyErr_Fetch(&t, &v, &tb);
			PyErr_NormalizeException(&t, &v, &tb);
			PyObject* code = v ? PyObject_GetAttrString(v, "code") : nullptr;
			if (code && PyLong_Check(code)) status = int(PyLong_AsLong(code));
			else if (code && code != Py_None) {
				PyObject_Print(code, stderr, Py_PRINT_RAW);
				std::fputc('\n', stderr);
				status = 1;
			}
			Py_XDECREF(code);
			Py_XDECREF(t);
			Py_XDECREF(v);
			Py_XDECREF(tb);
		} else {
			PyErr_Print();
			status = 1;
		}
	} else {
		Py_DECREF(r);
		PyObject* s = PyDict_GetItemString(globals, "_yadeExitStatus");
		if (s && PyLong_Check(s)) status = int(PyLong_AsLong(s));
	}
	// stop a simulation still running before the interpreter goes away
	PyObject* rt = PyImport_AddModule("yade.runtime");
	if (rt) {
		PyObject* fin = PyObject_CallMethod(rt, "_finish", nullptr);
		if (!fin) PyErr_Clear();
		Py_XDECREF(fin);
	}
	// finalizing flushes and closes what the script left open
	if (Py_FinalizeEx() < 0 && status == 0) status = 120;
	std::fflush(stdout);
	std::fflush(stderr);
	// static destructors have nothing to save; skipping them avoids tearing down a scene twice
	_exit(status);
}
