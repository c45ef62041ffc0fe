// Python binding of the math types (see minieigen.hpp).
//
// Precision: nothing here assumes Real is double. Scalars cross the Python boundary as Python float
// (C++ double) through toPy()/fromPy() below; inside, everything is computed in Real. With a long double
// (or float128) build, values passed from or to Python are therefore rounded to double, and so is the
// text produced by repr()/str() (formatting goes through double, which is what Python's float holds).
//
// Everything is in one translation unit on purpose (compile time).
// Silence Boost 1.74's deprecation pragmas emitted by boost/python.hpp (harmless if defined elsewhere).
#ifndef BOOST_BIND_GLOBAL_PLACEHOLDERS
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#endif
#ifndef BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#endif

#include "py/minieigen.hpp"
#include "lib/base/Math.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <boost/python.hpp>
#include <boost/python/raw_function.hpp>

#include <string>
#include <type_traits>

namespace yade {
namespace {

namespace py = boost::python;

// ───────────────────────────── Python boundary helpers ─────────────────────────────

// Scalar type a given C++ scalar has at the Python boundary: int stays int, any floating type is double.
template <class S> using PyScalar = std::conditional_t<std::is_integral<S>::value, int, double>;

template <class S> inline PyScalar<S> toPy(const S& x) { return static_cast<PyScalar<S>>(x); }
template <class S> inline S           fromPy(const PyScalar<S>& x) { return S(x); }

[[noreturn]] void raise(PyObject* excType, const std::string& msg)
{
	PyErr_SetString(excType, msg.c_str());
	py::throw_error_already_set();
	throw 0;  // not reached (throw_error_already_set throws)
}

// Python-style index: negative counts from the end, IndexError when out of range.
Eigen::Index normIndex(long i, long n)
{
	if (i < 0) i += n;
	if (i < 0 || i >= n) raise(PyExc_IndexError, "index out of range (size " + std::to_string(n) + ")");
	return Eigen::Index(i);
}

// Number formatting for repr: Python's repr of the float (shortest string that round-trips), with a
// trailing ".0" dropped, so 2.0 → "2", 0.1 → "0.1", 1e-05 → "1e-05". Non-double Reals are converted to
// double first (see the note at the top of this file).
std::string num2str(double x)
{
	char* s = PyOS_double_to_string(x, 'r', 0, 0, nullptr);
	if (!s) py::throw_error_already_set();  // MemoryError
	std::string ret(s);
	PyMem_Free(s);
	if (ret.size() > 2 && ret.compare(ret.size() - 2, 2, ".0") == 0) ret.resize(ret.size() - 2);
	return ret;
}
std::string num2str(int x) { return std::to_string(x); }
template <class S> std::string scalar2str(const S& x) { return num2str(toPy(x)); }

// Coefficients of a dense object, row-major: "a,b,c" within a row, rows separated by rowSep.
template <class M> std::string coeffs2str(const M& m, const char* rowSep)
{
	std::string ret;
	for (Eigen::Index r = 0; r < m.rows(); ++r) {
		if (r > 0) ret += rowSep;
		for (Eigen::Index c = 0; c < m.cols(); ++c) {
			if (c > 0) ret += ",";
			ret += scalar2str(m(r, c));
		}
	}
	return ret;
}

std::string className(const py::object& self) { return py::extract<std::string>(self.attr("__class__").attr("__name__"))(); }

// C++ object wrapped by a Python instance (self)
template <class T> T& ref(const py::object& self) { return py::extract<T&>(self)(); }

// ───────────────────────────── from-python converters (sequences) ─────────────────────────────

struct PyRef { // owns a new reference
	PyObject* p;
	explicit PyRef(PyObject* p_) : p(p_) { }
	~PyRef() { Py_XDECREF(p); }
	PyRef(const PyRef&) = delete;
	PyRef& operator=(const PyRef&) = delete;
};

bool isSequence(PyObject* o) { return PySequence_Check(o) && !PyUnicode_Check(o) && !PyBytes_Check(o) && !PyByteArray_Check(o); }

Py_ssize_t seqLen(PyObject* o)
{
	Py_ssize_t n = PySequence_Size(o);
	if (n < 0) PyErr_Clear();
	return n;
}

// A number usable as a floating-point coefficient: float, int, bool, numpy scalars, anything with __float__.
bool readScalar(PyObject* o, double& out)
{
	if (PyFloat_Check(o)) {
		out = PyFloat_AS_DOUBLE(o);
		return true;
	}
	if (PyUnicode_Check(o) || PyBytes_Check(o) || !(PyLong_Check(o) || PyNumber_Check(o))) return false;
	out = PyFloat_AsDouble(o);
	if (out == -1.0 && PyErr_Occurred()) {
		PyErr_Clear();
		return false;
	}
	return true;
}
// An integer coefficient: int, bool, numpy integers (anything with __index__); floats are refused.
bool readScalar(PyObject* o, int& out)
{
	if (PyFloat_Check(o) || !PyIndex_Check(o)) return false;
	long v = PyLong_AsLong(o);
	if (v == -1 && PyErr_Occurred()) {
		PyErr_Clear();
		return false;
	}
	if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) return false;
	out = int(v);
	return true;
}
template <class S> bool readItem(PyObject* seq, Py_ssize_t i, S& out)
{
	PyRef          item(PySequence_GetItem(seq, i));
	PyScalar<S>    v;
	if (!item.p) {
		PyErr_Clear();
		return false;
	}
	if (!readScalar(item.p, v)) return false;
	out = fromPy<S>(v);
	return true;
}

// Fixed-size Eigen vector/matrix from a Python sequence: vectors from a flat sequence of the right length;
// matrices from a sequence of rows (each a sequence) or from a flat row-major sequence of all coefficients.
template <class M> struct SeqToEigen {
	using S                  = typename M::Scalar;
	static constexpr int R   = M::RowsAtCompileTime;
	static constexpr int C   = M::ColsAtCompileTime;

	static bool read(PyObject* o, M& m)
	{
		if (!isSequence(o)) return false;
		const Py_ssize_t n = seqLen(o);
		if (C == 1) {
			if (n != R) return false;
			for (int i = 0; i < R; ++i)
				if (!readItem(o, i, m(i, 0))) return false;
			return true;
		}
		if (n == R) {
			for (int r = 0; r < R; ++r) {
				PyRef row(PySequence_GetItem(o, r));
				if (!row.p) {
					PyErr_Clear();
					return false;
				}
				if (!isSequence(row.p) || seqLen(row.p) != C) return false;
				for (int c = 0; c < C; ++c)
					if (!readItem(row.p, c, m(r, c))) return false;
			}
			return true;
		}
		if (n == R * C) {
			for (int i = 0; i < R * C; ++i)
				if (!readItem(o, i, m(i / C, i % C))) return false;
			return true;
		}
		return false;
	}
	static void* convertible(PyObject* o)
	{
		if (!isSequence(o)) return nullptr;
		M tmp;
		return read(o, tmp) ? o : nullptr;
	}
	static void construct(PyObject* o, py::converter::rvalue_from_python_stage1_data* data)
	{
		void* storage = reinterpret_cast<py::converter::rvalue_from_python_storage<M>*>(data)->storage.bytes;
		M*    m       = new (storage) M;
		if (!read(o, *m)) raise(PyExc_TypeError, "sequence changed while being converted");
		data->convertible = storage;
	}
	static void registerConverter() { py::converter::registry::push_back(&convertible, &construct, py::type_id<M>()); }
};

// Scalars from numpy (and other) number objects which boost::python's builtin converters refuse: its double
// converter takes only int and float (and their subclasses, e.g. numpy.float64), its integer converters
// only int. These fallbacks (tried after the builtin ones) add numpy.int64, numpy.float32 etc. and anything
// with __index__ (integers) or __float__ (double); registered once, they apply to every wrapped function.
template <class T> struct NumberFallback {
	static bool read(PyObject* o, T& out)
	{
		if constexpr (std::is_integral<T>::value) {
			if (PyFloat_Check(o) || !PyIndex_Check(o)) return false;
			long long v = PyLong_AsLongLong(o);
			if ((v == -1 && PyErr_Occurred()) || v < (long long)std::numeric_limits<T>::min() || v > (long long)std::numeric_limits<T>::max()) {
				PyErr_Clear();
				return false;
			}
			out = T(v);
			return true;
		} else {
			double d;
			if (!readScalar(o, d)) return false;
			out = d;
			return true;
		}
	}
	static void* convertible(PyObject* o)
	{
		T tmp;
		return read(o, tmp) ? o : nullptr;
	}
	static void construct(PyObject* o, py::converter::rvalue_from_python_stage1_data* data)
	{
		void* storage = reinterpret_cast<py::converter::rvalue_from_python_storage<T>*>(data)->storage.bytes;
		T*    t       = new (storage) T;
		if (!read(o, *t)) raise(PyExc_TypeError, "number conversion failed");
		data->convertible = storage;
	}
	static void registerConverter() { py::converter::registry::push_back(&convertible, &construct, py::type_id<T>()); }
};

// ───────────────────────────── operations shared by vectors and matrices ─────────────────────────────

template <class M> struct Dense {
	using S                  = typename M::Scalar;
	using PS                 = PyScalar<S>;
	static constexpr bool Fp = !std::is_integral<S>::value;
	static constexpr int  R  = M::RowsAtCompileTime;
	static constexpr int  C  = M::ColsAtCompileTime;

	static M          add(const M& a, const M& b) { return a + b; }
	static M          sub(const M& a, const M& b) { return a - b; }
	static M          rsub(const M& a, const M& b) { return b - a; }
	static M          neg(const M& a) { return -a; }
	static M          mulS(const M& a, PS s) { return a * fromPy<S>(s); }
	static M          divS(const M& a, PS s) { return a / fromPy<S>(s); }
	static py::object iadd(py::object self, const M& b)
	{
		ref<M>(self) += b;
		return self;
	}
	static py::object isub(py::object self, const M& b)
	{
		ref<M>(self) -= b;
		return self;
	}
	static py::object imulS(py::object self, PS s)
	{
		ref<M>(self) *= fromPy<S>(s);
		return self;
	}
	static py::object idivS(py::object self, PS s)
	{
		ref<M>(self) /= fromPy<S>(s);
		return self;
	}
	static bool eq(const M& a, const M& b) { return a == b; }
	static bool ne(const M& a, const M& b) { return a != b; }

	static M  Zero() { return M::Zero(); }
	static M  Ones() { return M::Ones(); }
	static M  Random() { return M::Random(); }
	static PS maxAbsCoeff(const M& a) { return toPy(a.array().abs().maxCoeff()); }
	static PS minCoeff(const M& a) { return toPy(a.minCoeff()); }
	static PS maxCoeff(const M& a) { return toPy(a.maxCoeff()); }
	static PS sum(const M& a) { return toPy(a.sum()); }
	static PS prod(const M& a) { return toPy(a.prod()); }
	static PS squaredNorm(const M& a) { return toPy(a.squaredNorm()); }
	static M  cwiseAbs(const M& a) { return a.cwiseAbs(); }
	static M  cwiseMax(const M& a, const M& b) { return a.cwiseMax(b); }
	static M  cwiseMin(const M& a, const M& b) { return a.cwiseMin(b); }
	static M  cwiseProduct(const M& a, const M& b) { return a.cwiseProduct(b); }
	static int rows(const M&) { return R; }
	static int cols(const M&) { return C; }

	// integer ones
	static long meanInt(const M& a) { return long(a.sum()) / long(a.size()); }
	static bool isApproxInt(const M& a, const M& b, double prec)
	{
		const double d = (a - b).template cast<double>().squaredNorm(), p = prec * prec;
		return d <= p * std::min(a.template cast<double>().squaredNorm(), b.template cast<double>().squaredNorm());
	}
	// floating-point only
	static double mean(const M& a) { return toPy(a.mean()); }
	static double norm(const M& a) { return toPy(a.norm()); }
	static M      normalized(const M& a) { return a.normalized(); }
	static void   normalize(M& a) { a.normalize(); }
	static bool   isApprox(const M& a, const M& b, double prec) { return a.isApprox(b, fromPy<S>(prec)); }
	static M      pruned(const M& a, double absTol)
	{
		using std::abs;  // and abs() found by ADL for multiprecision Reals
		M       ret(a);
		const S tol(fromPy<S>(absTol));
		for (Eigen::Index i = 0; i < ret.size(); ++i)
			if (abs(ret.data()[i]) < tol) ret.data()[i] = S(0);
		return ret;
	}

	template <class Cls> static void common(Cls& cl)
	{
		cl.def("__add__", &add)
		        .def("__radd__", &add)  // (1,2,3)+v is not reached (tuple.__add__ raises), numpy_array+v is
		        .def("__sub__", &sub)
		        .def("__rsub__", &rsub)
		        .def("__neg__", &neg)
		        .def("__mul__", &mulS)
		        .def("__rmul__", &mulS)
		        .def("__iadd__", &iadd)
		        .def("__isub__", &isub)
		        .def("__imul__", &imulS)
		        .def("__eq__", &eq)
		        .def("__ne__", &ne)
		        .add_static_property("Zero", &Zero)
		        .add_static_property("Ones", &Ones)
		        .def("Random", &Random, "Random coefficients in [-1,1].")
		        .staticmethod("Random")
		        .def("maxAbsCoeff", &maxAbsCoeff)
		        .def("minCoeff", &minCoeff)
		        .def("maxCoeff", &maxCoeff)
		        .def("sum", &sum)
		        .def("prod", &prod)
		        .def("squaredNorm", &squaredNorm)
		        .def("cwiseAbs", &cwiseAbs)
		        .def("cwiseMax", &cwiseMax)
		        .def("cwiseMin", &cwiseMin)
		        .def("cwiseProduct", &cwiseProduct)
		        .def("rows", &rows)
		        .def("cols", &cols);
		// mutable value types: unhashable (like list)
		cl.setattr("__hash__", py::object());
		// numpy defers binary operators to us: numpy.float64(2)*v is a vector (via __rmul__), not an ndarray
		cl.setattr("__array_ufunc__", py::object());
		if constexpr (Fp) {
			cl.def("__truediv__", &divS)
			        .def("__itruediv__", &idivS)
			        .def("mean", &mean)
			        .def("norm", &norm)
			        .def("normalized", &normalized)
			        .def("normalize", &normalize, "Normalize in place.")
			        .def("isApprox", &isApprox, (py::arg("other"), py::arg("prec") = 1e-12))
			        .def("pruned", &pruned, (py::arg("absTol") = 1e-6), "Copy with coefficients smaller than absTol (in absolute value) set to zero.");
		} else {
			cl.def("mean", &meanInt, "Mean value over all elements (integer division, as Eigen's).")
			        .def("isApprox", &isApproxInt, (py::arg("other"), py::arg("prec") = 0), "|self-other|^2 <= prec^2 min(|self|^2,|other|^2); with prec=0, equality.");
		}
	}
};

// Vector6 ↔ symmetric tensor (Voigt notation xx,yy,zz,yz,zx,xy; strain doubles the off-diagonal terms)
Vector6r matrix3ToVoigt(const Matrix3r& m, bool strain)
{
	const Real k = strain ? Real(2) : Real(1);
	Vector6r   ret;
	ret << m(0, 0), m(1, 1), m(2, 2), k * Real(.5) * (m(1, 2) + m(2, 1)), k * Real(.5) * (m(2, 0) + m(0, 2)), k * Real(.5) * (m(0, 1) + m(1, 0));
	return ret;
}
Matrix3r voigtToMatrix3(const Vector6r& v, bool strain)
{
	const Real k = strain ? Real(.5) : Real(1);
	Matrix3r   ret;
	ret << v[0], k * v[5], k * v[4], k * v[5], v[1], k * v[3], k * v[4], k * v[3], v[2];
	return ret;
}

// ───────────────────────────── vectors ─────────────────────────────

template <class V> struct Vec : Dense<V> {
	using B = Dense<V>;
	using typename B::S;
	using typename B::PS;
	static constexpr int N = V::RowsAtCompileTime;
	using MatN             = Eigen::Matrix<S, N, N>;
	using V3               = Eigen::Matrix<S, 3, 1>;
	using V2               = Eigen::Matrix<S, 2, 1>;

	static V* make0() { return new V(V::Zero()); }
	static V* makeCopy(const V& v) { return new V(v); }
	static V* make2(PS a, PS b) { V* v = new V; *v << S(a), S(b); return v; }
	static V* make3(PS a, PS b, PS c) { V* v = new V; *v << S(a), S(b), S(c); return v; }
	static V* make4(PS a, PS b, PS c, PS d) { V* v = new V; *v << S(a), S(b), S(c), S(d); return v; }
	static V* make6(PS a, PS b, PS c, PS d, PS e, PS f) { V* v = new V; *v << S(a), S(b), S(c), S(d), S(e), S(f); return v; }
	static V* make6hl(const V3& head, const V3& tail) { V* v = new V; *v << head, tail; return v; }

	static PS   get(const V& v, long i) { return toPy(v[normIndex(i, N)]); }
	static void set(V& v, long i, PS x) { v[normIndex(i, N)] = fromPy<S>(x); }
	static long len(const V&) { return N; }
	static PS   dot(const V& a, const V& b) { return toPy(a.dot(b)); }
	static V    unit(long i) { return V::Unit(normIndex(i, N)); }
	static V    identity() { return V::Identity(); }  // (Eigen's: the first unit vector)
	static V    UnitX() { return V::UnitX(); }
	static V    UnitY() { return V::UnitY(); }
	static V    UnitZ() { return V::UnitZ(); }
	static V    UnitW() { return V::UnitW(); }
	static V3   cross(const V3& a, const V3& b) { return a.cross(b); }
	static MatN outer(const V& a, const V& b) { return a * b.transpose(); }
	static MatN asDiagonal(const V& a) { return a.asDiagonal(); }
	static V2   xy(const V3& a) { return V2(a[0], a[1]); }
	static V2   yx(const V3& a) { return V2(a[1], a[0]); }
	static V2   xz(const V3& a) { return V2(a[0], a[2]); }
	static V2   zx(const V3& a) { return V2(a[2], a[0]); }
	static V2   yz(const V3& a) { return V2(a[1], a[2]); }
	static V2   zy(const V3& a) { return V2(a[2], a[1]); }
	static V3   head(const V& a) { return a.template head<3>(); }
	static V3   tail(const V& a) { return a.template tail<3>(); }

	static std::string repr(const py::object& self)
	{
		const V& v = ref<V>(self);
		return className(self) + "(" + coeffs2str(v.transpose(), ",") + ")";
	}
	static py::tuple args(const V& v)
	{
		py::list l;
		for (int i = 0; i < N; ++i)
			l.append(toPy(v[i]));
		return py::tuple(l);
	}
	static py::tuple reduce(const py::object& self) { return py::make_tuple(self.attr("__class__"), args(ref<V>(self))); }

	static void expose(const char* name, const char* doc)
	{
		SeqToEigen<V>::registerConverter();
		py::class_<V> cl(name, doc, py::no_init);
		cl.def("__init__", py::make_constructor(&make0));
		cl.def("__init__", py::make_constructor(&makeCopy), "Copy of a vector or of a sequence of numbers.");
		if constexpr (N == 2) cl.def("__init__", py::make_constructor(&make2));
		if constexpr (N == 3) cl.def("__init__", py::make_constructor(&make3));
		if constexpr (N == 4) cl.def("__init__", py::make_constructor(&make4));
		if constexpr (N == 6) {
			cl.def("__init__", py::make_constructor(&make6));
			cl.def("__init__", py::make_constructor(&make6hl), "From head and tail 3-vectors.");
		}
		B::common(cl);
		cl.def("__getitem__", &get)
		        .def("__setitem__", &set)
		        .def("__len__", &len)
		        .def("__repr__", &repr)
		        .def("__str__", &repr)
		        .def("__reduce__", &reduce)
		        .def("dot", &dot)
		        .def("Unit", &unit)
		        .staticmethod("Unit")
		        .add_static_property("UnitX", &UnitX)
		        .add_static_property("UnitY", &UnitY)
		        .add_static_property("Identity", &identity);
		if constexpr (N >= 3 && N <= 4) cl.add_static_property("UnitZ", &UnitZ);
		if constexpr (N == 4) cl.add_static_property("UnitW", &UnitW);
		if constexpr (N == 3) {
			cl.def("cross", &cross).def("xy", &xy).def("yx", &yx).def("xz", &xz).def("zx", &zx).def("yz", &yz).def("zy", &zy);
		}
		if constexpr (N == 6) cl.def("head", &head).def("tail", &tail);
		if constexpr (B::Fp && N == 6)
			cl.def("toSymmTensor", &voigtToMatrix3, (py::arg("strain") = false), "Symmetric Matrix3 from Voigt vector (xx,yy,zz,yz,zx,xy); strain=True halves the shear terms.");
		if constexpr (B::Fp && (N == 3 || N == 6)) cl.def("outer", &outer, "Outer product (matrix).").def("asDiagonal", &asDiagonal);
	}
};

// ───────────────────────────── matrices ─────────────────────────────

template <class M> struct Mat : Dense<M> {
	using B = Dense<M>;
	using typename B::S;
	using typename B::PS;
	static constexpr int N = M::RowsAtCompileTime;
	using VN               = Eigen::Matrix<S, N, 1>;

	static M* make0() { return new M(M::Zero()); }
	static M* makeCopy(const M& m) { return new M(m); }
	static M* makeDiag(const VN& d) { return new M(d.asDiagonal()); }
	static M* makeQuat(const Quaternionr& q) { return new M(q.toRotationMatrix()); }
	static M* make9(PS a, PS b, PS c, PS d, PS e, PS f, PS g, PS h, PS i)
	{
		M* m = new M;
		*m << S(a), S(b), S(c), S(d), S(e), S(f), S(g), S(h), S(i);
		return m;
	}
	static M* make3rows(const VN& r0, const VN& r1, const VN& r2)
	{
		M* m = new M;
		m->row(0) = r0;
		m->row(1) = r1;
		m->row(2) = r2;
		return m;
	}
	static M* make6rows(const VN& r0, const VN& r1, const VN& r2, const VN& r3, const VN& r4, const VN& r5)
	{
		M* m = new M;
		m->row(0) = r0;
		m->row(1) = r1;
		m->row(2) = r2;
		m->row(3) = r3;
		m->row(4) = r4;
		m->row(5) = r5;
		return m;
	}
	static M* make4blocks(const Matrix3r& ul, const Matrix3r& ur, const Matrix3r& ll, const Matrix3r& lr)
	{
		M* m = new M;
		*m << ul, ur, ll, lr;
		return m;
	}
	// Matrix6(36 numbers): more arguments than boost::python's init<> arity allows, hence a raw __init__
	// which builds the matrix and forwards it to the Matrix6(Matrix6) constructor.
	static py::object rawInit36(py::tuple args, py::dict kw)
	{
		py::object self = args[0];
		if (py::len(kw) > 0 || py::len(args) != N * N + 1)
			raise(PyExc_TypeError,
			      className(self) + "() takes no argument (zero matrix), a " + className(self) + " or a nested sequence, " + std::to_string(N) + " row vectors, 4 Matrix3 blocks, a diagonal vector or "
			              + std::to_string(N * N) + " numbers (row-major)");
		M m;
		for (int i = 0; i < N * N; ++i) {
			const py::object arg(args[i + 1]);
			py::extract<PS>  e(arg);
			if (!e.check()) raise(PyExc_TypeError, "argument " + std::to_string(i) + " is not a number");
			m(i / N, i % N) = fromPy<S>(e());
		}
		return self.attr("__init__")(m);
	}

	static std::pair<Eigen::Index, Eigen::Index> ij(const py::object& idx)
	{
		py::extract<py::tuple> t(idx);
		if (!t.check() || py::len(idx) != 2) raise(PyExc_TypeError, "matrix index must be an integer (row) or a pair of integers");
		const py::object  i0(idx[0]), j0(idx[1]);  // named: extract<> does not own its source
		py::extract<long> i(i0), j(j0);
		if (!i.check() || !j.check()) raise(PyExc_TypeError, "matrix indices must be integers");
		return {normIndex(i(), N), normIndex(j(), N)};
	}
	static py::object get(const M& m, const py::object& idx)
	{
		py::extract<long> row(idx);
		if (row.check()) return py::object(VN(m.row(normIndex(row(), N)).transpose()));
		auto p = ij(idx);
		return py::object(toPy(m(p.first, p.second)));
	}
	static void set(M& m, const py::object& idx, const py::object& val)
	{
		py::extract<long> row(idx);
		if (row.check()) {
			const Eigen::Index  r = normIndex(row(), N);
			py::extract<VN>     v(val);
			if (!v.check()) raise(PyExc_TypeError, "a matrix row must be assigned a vector of " + std::to_string(N) + " numbers");
			m.row(r) = v().transpose();
			return;
		}
		auto             p = ij(idx);
		py::extract<PS> x(val);
		if (!x.check()) raise(PyExc_TypeError, "a matrix element must be assigned a number");
		m(p.first, p.second) = fromPy<S>(x());
	}
	static long       len(const M&) { return N; }
	static M          Identity() { return M::Identity(); }
	static M          mulM(const M& a, const M& b) { return a * b; }
	static VN         mulV(const M& a, const VN& v) { return a * v; }
	static py::object imulM(py::object self, const M& b)
	{
		M& a = py::extract<M&>(self)();
		a    = M(a * b);
		return self;
	}
	static M      transpose(const M& m) { return m.transpose(); }
	static M      inverse(const M& m) { return m.inverse(); }
	static double trace(const M& m) { return toPy(m.trace()); }
	static double determinant(const M& m) { return toPy(m.determinant()); }
	static VN     diagonal(const M& m) { return m.diagonal(); }
	static VN     row(const M& m, long i) { return m.row(normIndex(i, N)).transpose(); }
	static VN     col(const M& m, long i) { return m.col(normIndex(i, N)); }
	static Matrix3r ul(const M& m) { return m.template topLeftCorner<3, 3>(); }
	static Matrix3r ur(const M& m) { return m.template topRightCorner<3, 3>(); }
	static Matrix3r ll(const M& m) { return m.template bottomLeftCorner<3, 3>(); }
	static Matrix3r lr(const M& m) { return m.template bottomRightCorner<3, 3>(); }

	// decompositions (Matrix3 and Matrix6)
	static py::tuple spectralDecomposition(const M& m)
	{
		Eigen::SelfAdjointEigenSolver<M> es(m);
		return py::make_tuple(M(es.eigenvectors()), VN(es.eigenvalues()));
	}
	static py::tuple svd(const M& m)
	{
		Eigen::JacobiSVD<M> s(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
		return py::make_tuple(M(s.matrixU()), VN(s.singularValues()), M(s.matrixV()));
	}
	// m = U·P with U orthogonal, P symmetric positive semi-definite (from the SVD m = W·S·Vᵀ: U = W·Vᵀ, P = V·S·Vᵀ)
	static py::tuple polarDecomposition(const M& m)
	{
		Eigen::JacobiSVD<M> s(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
		const M             V = s.matrixV();
		return py::make_tuple(M(s.matrixU() * V.transpose()), M(V * s.singularValues().asDiagonal() * V.transpose()));
	}

	static std::string repr(const py::object& self)
	{
		const M& m = ref<M>(self);
		return className(self) + "(" + coeffs2str(m, ", ") + ")";
	}
	static py::tuple reduce(const py::object& self)
	{
		const M& m = ref<M>(self);
		py::list l;
		if constexpr (N == 3) {
			for (int i = 0; i < N * N; ++i)
				l.append(toPy(m(i / N, i % N)));
		} else {
			for (int i = 0; i < N; ++i)
				l.append(VN(m.row(i).transpose()));
		}
		return py::make_tuple(self.attr("__class__"), py::tuple(l));
	}

	static void expose(const char* name, const char* doc)
	{
		SeqToEigen<M>::registerConverter();
		py::class_<M> cl(name, doc, py::no_init);
		if constexpr (N == 6) cl.def("__init__", py::raw_function(&rawInit36));  // tried last (overloads are tried in reverse order)
		cl.def("__init__", py::make_constructor(&make0), "Zero matrix.");
		cl.def("__init__", py::make_constructor(&makeDiag), "Diagonal matrix.");
		cl.def("__init__", py::make_constructor(&makeCopy), "Copy of a matrix, or from a sequence of rows or a flat row-major sequence.");
		if constexpr (N == 3) {
			cl.def("__init__", py::make_constructor(&makeQuat), "Rotation matrix.");
			cl.def("__init__", py::make_constructor(&make9), "9 numbers, row-major.");
			cl.def("__init__", py::make_constructor(&make3rows), "3 rows.");
		} else {
			cl.def("__init__", py::make_constructor(&make6rows), "6 rows.");
			cl.def("__init__", py::make_constructor(&make4blocks), "4 Matrix3 blocks: upper-left, upper-right, lower-left, lower-right.");
		}
		B::common(cl);
		cl.def("__mul__", &mulV)
		        .def("__mul__", &mulM)
		        .def("__imul__", &imulM)
		        .def("__getitem__", &get)
		        .def("__setitem__", &set)
		        .def("__len__", &len)
		        .def("__repr__", &repr)
		        .def("__str__", &repr)
		        .def("__reduce__", &reduce)
		        .add_static_property("Identity", &Identity)
		        .def("transpose", &transpose)
		        .def("inverse", &inverse)
		        .def("trace", &trace)
		        .def("determinant", &determinant)
		        .def("diagonal", &diagonal)
		        .def("row", &row)
		        .def("col", &col);
		// the decompositions under both their documented names (both sizes)
		cl.def("selfAdjointEigenDecomposition", &spectralDecomposition, "Compute eigen (spectral) decomposition of symmetric matrix, returns (eigVecs,eigVals): eigVecs orthogonal with the normalized eigenvectors as columns; self=eigVecs*diag(eigVals)*eigVecs.transpose().")
		        .def("spectralDecomposition", &spectralDecomposition, "Alias for selfAdjointEigenDecomposition.")
		        .def("jacobiSVD", &svd, "Compute SVD decomposition of square matrix, returns (U,S,V) such that self=U*S*V.transpose().")
		        .def("svd", &svd, "Alias for jacobiSVD.")
		        .def("computeUnitaryPositive", &polarDecomposition, "Compute polar decomposition (unitary matrix U and positive semi-definite symmetric matrix P such that self=U*P).")
		        .def("polarDecomposition", &polarDecomposition, "Alias for computeUnitaryPositive.");
		if constexpr (N == 3) {
			cl.def("toVoigt", &matrix3ToVoigt, (py::arg("strain") = false), "Voigt vector (xx,yy,zz,yz,zx,xy) of the symmetric part; strain=True doubles the shear terms.");
		} else {
			cl.def("ul", &ul).def("ur", &ur).def("ll", &ll).def("lr", &lr);
		}
	}
};

// ───────────────────────────── quaternion ─────────────────────────────

struct Quat {
	using Q = Quaternionr;
	static Q* make0() { return new Q(Q::Identity()); }
	static Q* makeCopy(const Q& q) { return new Q(q); }
	static Q* makeAxisAngle(const Vector3r& axis, double angle) { return new Q(AngleAxisr(fromPy<Real>(angle), axis.normalized())); }
	static Q* makeAngleAxis(double angle, const Vector3r& axis) { return makeAxisAngle(axis, angle); }
	static Q* makeWXYZ(double w, double x, double y, double z) { return new Q(Real(w), Real(x), Real(y), Real(z)); }
	static Q* makeMatrix(const Matrix3r& m) { return new Q(m); }
	static Q* makeTwoVectors(const Vector3r& u, const Vector3r& v)
	{
		Q* q = new Q;
		q->setFromTwoVectors(u, v);
		return q;
	}

	static py::tuple toAxisAngle(const Q& q)
	{
		AngleAxisr aa(q);
		return py::make_tuple(Vector3r(aa.axis()), toPy(aa.angle()));
	}
	static Vector3r toRotationVector(const Q& q)
	{
		AngleAxisr aa(q);
		return Vector3r(aa.axis() * aa.angle());
	}
	static py::tuple toAngleAxis(const Q& q)
	{
		AngleAxisr aa(q);
		return py::make_tuple(toPy(aa.angle()), Vector3r(aa.axis()));
	}
	static double   get(const Q& q, long i) { return toPy(q.coeffs()[normIndex(i, 4)]); }
	static void     set(Q& q, long i, double x) { q.coeffs()[normIndex(i, 4)] = fromPy<Real>(x); }
	static long     len(const Q&) { return 4; }
	static Q        Identity() { return Q::Identity(); }
	static Q        mulQ(const Q& a, const Q& b) { return a * b; }
	static Vector3r mulV(const Q& a, const Vector3r& v) { return a * v; }
	static py::object imulQ(py::object self, const Q& b)
	{
		Q& a = py::extract<Q&>(self)();
		a    = Q(a * b);
		return self;
	}
	static bool     eq(const Q& a, const Q& b) { return a.coeffs() == b.coeffs(); }
	static bool     ne(const Q& a, const Q& b) { return a.coeffs() != b.coeffs(); }
	static Matrix3r toRotationMatrix(const Q& q) { return q.toRotationMatrix(); }
	static Q        conjugate(const Q& q) { return q.conjugate(); }
	static Q        inverse(const Q& q) { return q.inverse(); }
	static double   norm(const Q& q) { return toPy(q.norm()); }
	static double   squaredNorm(const Q& q) { return toPy(q.squaredNorm()); }
	static void     normalize(Q& q) { q.normalize(); }
	static Q        normalized(const Q& q) { return q.normalized(); }
	static Q        slerp(const Q& q, double t, const Q& other) { return q.slerp(fromPy<Real>(t), other); }
	static double   angularDistance(const Q& q, const Q& other) { return toPy(q.angularDistance(other)); }
	static double   dot(const Q& q, const Q& other) { return toPy(q.dot(other)); }
	static bool     isApprox(const Q& q, const Q& other, double prec) { return q.isApprox(other, fromPy<Real>(prec)); }
	static void     setFromTwoVectors(Q& q, const Vector3r& u, const Vector3r& v) { q.setFromTwoVectors(u, v); }
	static double   getW(const Q& q) { return toPy(q.w()); }
	static double   getX(const Q& q) { return toPy(q.x()); }
	static double   getY(const Q& q) { return toPy(q.y()); }
	static double   getZ(const Q& q) { return toPy(q.z()); }
	static void     setW(Q& q, double v) { q.w() = fromPy<Real>(v); }
	static void     setX(Q& q, double v) { q.x() = fromPy<Real>(v); }
	static void     setY(Q& q, double v) { q.y() = fromPy<Real>(v); }
	static void     setZ(Q& q, double v) { q.z() = fromPy<Real>(v); }

	static std::string repr(const py::object& self)
	{
		const AngleAxisr aa(ref<Q>(self));
		return className(self) + "((" + coeffs2str(Vector3r(aa.axis()).transpose(), ",") + ")," + scalar2str(aa.angle()) + ")";
	}
	static py::tuple reduce(const py::object& self)
	{
		const Q& q = ref<Q>(self);
		return py::make_tuple(self.attr("__class__"), py::make_tuple(toPy(q.w()), toPy(q.x()), toPy(q.y()), toPy(q.z())));
	}

	static void expose()
	{
		py::class_<Q> cl("Quaternion", "Quaternion representing a rotation; q[0..3] are the coefficients x,y,z,w.", py::no_init);
		cl.def("__init__", py::make_constructor(&make0), "Identity.")
		        .def("__init__", py::make_constructor(&makeCopy))
		        .def("__init__", py::make_constructor(&makeMatrix), "From a rotation matrix.")
		        .def("__init__", py::make_constructor(&makeWXYZ), "From coefficients w,x,y,z (not normalized).")
		        .def("__init__", py::make_constructor(&makeTwoVectors), "Rotation taking the direction of the first vector to the second.")
		        .def("__init__", py::make_constructor(&makeAngleAxis), "From angle and axis (axis is normalized).")
		        .def("__init__", py::make_constructor(&makeAxisAngle), "From axis and angle (axis is normalized).")
		        .def("__getitem__", &get)
		        .def("__setitem__", &set)
		        .def("__len__", &len)
		        .def("__mul__", &mulV)
		        .def("__mul__", &mulQ)
		        .def("__imul__", &imulQ)
		        .def("__eq__", &eq)
		        .def("__ne__", &ne)
		        .def("__repr__", &repr)
		        .def("__str__", &repr)
		        .def("__reduce__", &reduce)
		        .add_static_property("Identity", &Identity)
		        .def("toAxisAngle", &toAxisAngle, "(axis, angle)")
		        .def("toRotationVector", &toRotationVector, "The rotation as one vector: axis times angle.")
		        .def("toAngleAxis", &toAngleAxis, "(angle, axis)")
		        .def("toRotationMatrix", &toRotationMatrix)
		        .def("Rotate", &mulV, "Rotate a vector.")
		        .def("conjugate", &conjugate)
		        .def("inverse", &inverse)
		        .def("norm", &norm)
		        .def("squaredNorm", &squaredNorm)
		        .def("normalize", &normalize, "Normalize in place.")
		        .def("normalized", &normalized)
		        .def("slerp", &slerp, (py::arg("t"), py::arg("other")))
		        .def("angularDistance", &angularDistance)
		        .def("dot", &dot)
		        .def("isApprox", &isApprox, (py::arg("other"), py::arg("prec") = 1e-12))
		        .def("setFromTwoVectors", &setFromTwoVectors)
		        .add_property("w", &getW, &setW)
		        .add_property("x", &getX, &setX)
		        .add_property("y", &getY, &setY)
		        .add_property("z", &getZ, &setZ);
		cl.setattr("__hash__", py::object());
	}
};

// ───────────────────────────── aligned boxes ─────────────────────────────

template <class Box> struct BoxW {
	using V                = typename Box::VectorType;
	static constexpr int N = V::RowsAtCompileTime;

	static Box*   make0() { return new Box; }  // empty box
	static Box*   makeCopy(const Box& b) { return new Box(b); }
	static Box*   make2(const V& mn, const V& mx) { return new Box(mn, mx); }
	static V&     getMin(Box& b) { return b.min(); }
	static V&     getMax(Box& b) { return b.max(); }
	static void   setMin(Box& b, const V& v) { b.min() = v; }
	static void   setMax(Box& b, const V& v) { b.max() = v; }
	static V      get(const Box& b, long i) { return normIndex(i, 2) == 0 ? b.min() : b.max(); }
	static void   set(Box& b, long i, const V& v) { (normIndex(i, 2) == 0 ? b.min() : b.max()) = v; }
	static long   len(const Box&) { return 2; }
	static double volume(const Box& b) { return toPy(b.volume()); }
	static V      center(const Box& b) { return b.center(); }
	static V      sizes(const Box& b) { return b.sizes(); }
	static bool   containsPt(const Box& b, const V& p) { return b.contains(p); }
	static bool   containsBox(const Box& b, const Box& o) { return b.contains(o); }
	static void   extendPt(Box& b, const V& p) { b.extend(p); }
	static void   extendBox(Box& b, const Box& o) { b.extend(o); }
	static Box    intersection(const Box& b, const Box& o) { return b.intersection(o); }
	static Box    merged(const Box& b, const Box& o) { return b.merged(o); }
	static void   clamp(Box& b, const Box& o) { b.clamp(o); }  // (in place: self becomes its intersection with o)
	static bool   empty(const Box& b) { return b.isEmpty(); }
	static void   setEmpty(Box& b) { b.setEmpty(); }
	static bool   eq(const Box& a, const Box& b) { return a.min() == b.min() && a.max() == b.max(); }
	static bool   ne(const Box& a, const Box& b) { return !eq(a, b); }

	static std::string repr(const py::object& self)
	{
		const Box& b = ref<Box>(self);
		return className(self) + "((" + coeffs2str(b.min().transpose(), ",") + "), (" + coeffs2str(b.max().transpose(), ",") + "))";
	}
	static py::tuple reduce(const py::object& self)
	{
		const Box& b = ref<Box>(self);
		// the default empty box has ±max(Real) corners, which overflow double when Real is wider
		if (eq(b, Box())) return py::make_tuple(self.attr("__class__"), py::tuple());
		return py::make_tuple(self.attr("__class__"), py::make_tuple(V(b.min()), V(b.max())));
	}

	static void expose(const char* name)
	{
		py::class_<Box> cl(name, "Axis-aligned box given by its min and max corners; box[0] is min, box[1] is max.", py::no_init);
		cl.def("__init__", py::make_constructor(&make0), "Empty box.")
		        .def("__init__", py::make_constructor(&makeCopy))
		        .def("__init__", py::make_constructor(&make2), "From min and max corners.")
		        .add_property("min", py::make_function(&getMin, py::return_internal_reference<>()), &setMin)
		        .add_property("max", py::make_function(&getMax, py::return_internal_reference<>()), &setMax)
		        .def("__getitem__", &get)
		        .def("__setitem__", &set)
		        .def("__len__", &len)
		        .def("__eq__", &eq)
		        .def("__ne__", &ne)
		        .def("__repr__", &repr)
		        .def("__str__", &repr)
		        .def("__reduce__", &reduce)
		        .def("volume", &volume)
		        .def("center", &center)
		        .def("sizes", &sizes)
		        .def("contains", &containsBox)
		        .def("contains", &containsPt)
		        .def("extend", &extendBox)
		        .def("extend", &extendPt)
		        .def("intersection", &intersection)
		        .def("merged", &merged)
		        .def("clamp", &clamp, "Clamp self to the other box (self becomes the intersection).")
		        .def("empty", &empty)
		        .def("setEmpty", &setEmpty);
		cl.setattr("__hash__", py::object());
	}
};

}  // namespace

void exposeMinieigen()
{
	static bool scalarConvertersDone = false;  // global registrations: once per process
	if (!scalarConvertersDone) {
		scalarConvertersDone = true;
		NumberFallback<double>::registerConverter();
		NumberFallback<int>::registerConverter();
		NumberFallback<long>::registerConverter();
	}
	py::docstring_options docOpts(/*user*/ true, /*py signatures*/ true, /*c++ signatures*/ false);

	Vec<Vector2r>::expose("Vector2", "2-dimensional float vector.");
	Vec<Vector2i>::expose("Vector2i", "2-dimensional integer vector.");
	Vec<Vector3r>::expose("Vector3", "3-dimensional float vector.");
	Vec<Vector3i>::expose("Vector3i", "3-dimensional integer vector.");
	Vec<Vector4r>::expose("Vector4", "4-dimensional float vector.");
	Vec<Vector6r>::expose("Vector6", "6-dimensional float vector.");
	Vec<Vector6i>::expose("Vector6i", "6-dimensional integer vector.");
	Mat<Matrix3r>::expose("Matrix3", "3x3 float matrix.");
	Mat<Matrix6r>::expose("Matrix6", "6x6 float matrix.");
	Quat::expose();
	BoxW<AlignedBox3r>::expose("AlignedBox3");
	BoxW<AlignedBox2r>::expose("AlignedBox2");
}

namespace {
	template <class T> T echo(const T& v) { return v; }
	Real                 vector3Norm(Vector3r v) { return v.norm(); }  // (by value)
}

// The conversions of Python sequences to C++ arguments, for the tests (module yade._minieigenTest)
void exposeMinieigenTestHelpers()
{
	py::def("echoVector2", &echo<Vector2r>);
	py::def("echoVector2i", &echo<Vector2i>);
	py::def("echoVector3", &echo<Vector3r>);
	py::def("echoVector3i", &echo<Vector3i>);
	py::def("echoVector4", &echo<Vector4r>);
	py::def("echoVector6", &echo<Vector6r>);
	py::def("echoVector6i", &echo<Vector6i>);
	py::def("echoMatrix3", &echo<Matrix3r>);
	py::def("echoMatrix6", &echo<Matrix6r>);
	py::def("echoQuaternion", &echo<Quaternionr>);
	py::def("vector3Norm", &vector3Norm);
}

}  // namespace yade
