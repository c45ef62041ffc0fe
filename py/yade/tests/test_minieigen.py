# Unit tests of the minieigen binding (py/minieigen.cpp).
# The module under test is imported by the name in the environment variable MINIEIGEN_MODULE
# (default: yade.minieigenHP; a scratch extension built from py/minieigen.cpp alone may add echo* helpers).
# The echo*/vector3Norm helpers (conversions of Python sequences to C++ arguments) come from yade._minieigenTest in
# yade, or from the scratch module itself.
import copy
import importlib
import math
import os
import pickle
import unittest

try:
	import numpy
except ImportError:
	numpy = None

me = importlib.import_module(os.environ.get('MINIEIGEN_MODULE', 'yade.minieigenHP'))
Vector2, Vector2i, Vector3, Vector3i, Vector6, Vector6i = me.Vector2, me.Vector2i, me.Vector3, me.Vector3i, me.Vector6, me.Vector6i
Vector4 = getattr(me, 'Vector4', None)
Matrix3, Matrix6, Quaternion, AlignedBox2, AlignedBox3 = me.Matrix3, me.Matrix6, me.Quaternion, me.AlignedBox2, me.AlignedBox3

# the echo* helpers: in the module under test (a scratch build) or, in yade, in yade._minieigenTest
if not hasattr(me, 'echoVector3'):
	try:
		import sys
		import yade  # noqa: F401  (creates yade._minieigenTest)
		echoMod = sys.modules.get('yade._minieigenTest')
		if echoMod is not None:
			for _n in dir(echoMod):
				if _n.startswith('echo') or _n == 'vector3Norm':
					setattr(me, _n, getattr(echoMod, _n))
	except ImportError:
		pass
hasEcho = hasattr(me, 'echoVector3')


def _realIsDouble():
	"Whether the module computes in double (long double / float128 builds keep the 1e-17 below)."
	v = Vector3(1, 0, 0)
	v += (1e-17, 0, 0)
	v -= (1, 0, 0)
	return v[0] == 0


# With a higher-precision Real, values computed in C++ are rounded to double when they reach Python
# (repr, pickle), so exact round trips hold only for values that came from Python.
REAL_IS_DOUBLE = _realIsDouble()
needsNumpy = unittest.skipIf(numpy is None, 'numpy not available')
needsEcho = unittest.skipUnless(hasEcho, 'module has no echo* test helpers')


class Helpers(unittest.TestCase):
	def assertRealEqual(self, a, b):
		"Exact equality when Real is double, else equality up to double rounding."
		if REAL_IS_DOUBLE or not hasattr(a, 'isApprox'):
			self.assertEqual(a, b)
		else:
			self.assertTrue(a.isApprox(b, 1e-15), '%r != %r' % (a, b))

	def assertSeqAlmostEqual(self, a, b, places=12):
		a, b = list(a), list(b)
		self.assertEqual(len(a), len(b))
		for x, y in zip(a, b):
			self.assertAlmostEqual(x, y, places=places)

	def assertMatAlmostEqual(self, a, b, places=12):
		self.assertEqual(len(a), len(b))
		for i in range(len(a)):
			self.assertSeqAlmostEqual(a[i], b[i], places)


class TestConstruction(Helpers):
	def testVector3(self):
		self.assertEqual(tuple(Vector3()), (0, 0, 0))
		self.assertEqual(tuple(Vector3(1, 2, 3)), (1, 2, 3))
		self.assertEqual(tuple(Vector3((1, 2, 3))), (1, 2, 3))
		self.assertEqual(tuple(Vector3([1.5, 2, 3])), (1.5, 2, 3))
		v = Vector3(1, 2, 3)
		w = Vector3(v)
		self.assertEqual(w, v)
		w[0] = 10
		self.assertEqual(v[0], 1)  # a copy, not an alias
		self.assertIsInstance(Vector3(1, 2, 3)[0], float)

	def testVectorsOtherSizes(self):
		self.assertEqual(tuple(Vector2()), (0, 0))
		self.assertEqual(tuple(Vector2(1, 2)), (1, 2))
		self.assertEqual(tuple(Vector2((1, 2))), (1, 2))
		self.assertEqual(tuple(Vector6()), (0,) * 6)
		self.assertEqual(tuple(Vector6(1, 2, 3, 4, 5, 6)), (1, 2, 3, 4, 5, 6))
		self.assertEqual(tuple(Vector6([1, 2, 3, 4, 5, 6])), (1, 2, 3, 4, 5, 6))
		self.assertEqual(tuple(Vector6(Vector3(1, 2, 3), (4, 5, 6))), (1, 2, 3, 4, 5, 6))
		if Vector4:
			self.assertEqual(tuple(Vector4()), (0, 0, 0, 0))
			self.assertEqual(tuple(Vector4(1, 2, 3, 4)), (1, 2, 3, 4))
			self.assertEqual(tuple(Vector4((1, 2, 3, 4))), (1, 2, 3, 4))

	def testIntVectors(self):
		self.assertEqual(tuple(Vector2i()), (0, 0))
		self.assertEqual(tuple(Vector2i(1, 2)), (1, 2))
		self.assertEqual(tuple(Vector3i()), (0, 0, 0))
		self.assertEqual(tuple(Vector3i(1, 2, 3)), (1, 2, 3))
		self.assertEqual(tuple(Vector3i([1, 2, 3])), (1, 2, 3))
		self.assertEqual(tuple(Vector6i(1, 2, 3, 4, 5, 6)), (1, 2, 3, 4, 5, 6))
		self.assertEqual(tuple(Vector6i((1, 2, 3, 4, 5, 6))), (1, 2, 3, 4, 5, 6))
		self.assertIsInstance(Vector3i(1, 2, 3)[0], int)
		self.assertRaises(TypeError, Vector3i, 1.5, 2, 3)
		self.assertRaises(TypeError, Vector3i, (1.5, 2, 3))

	@needsNumpy
	def testFromNumpy(self):
		self.assertEqual(Vector3(numpy.array([1., 2., 3.])), Vector3(1, 2, 3))
		self.assertEqual(Vector3(numpy.array([1, 2, 3])), Vector3(1, 2, 3))
		self.assertEqual(Vector2(numpy.array([1., 2.])), Vector2(1, 2))
		self.assertEqual(Vector6(numpy.arange(6.)), Vector6(0, 1, 2, 3, 4, 5))
		self.assertEqual(Vector3i(numpy.array([1, 2, 3])), Vector3i(1, 2, 3))
		self.assertEqual(Matrix3(numpy.eye(3)), Matrix3.Identity)
		self.assertEqual(Matrix3(numpy.arange(9.).reshape(3, 3)), Matrix3(0, 1, 2, 3, 4, 5, 6, 7, 8))
		self.assertEqual(Matrix6(numpy.eye(6)), Matrix6.Identity)
		self.assertEqual(Vector3(numpy.float64(1.5), 2, 3)[0], 1.5)
		# and back
		self.assertEqual(list(numpy.array(Vector3(1, 2, 3))), [1, 2, 3])
		self.assertEqual(numpy.array(Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9)).shape, (3, 3))
		self.assertEqual(numpy.array(Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9))[1, 2], 6)

	@needsNumpy
	def testNumpyScalars(self):
		v = Vector3(numpy.int64(1), numpy.float32(2), numpy.float64(3))
		self.assertEqual(v, Vector3(1, 2, 3))
		self.assertEqual(v[numpy.int64(-1)], 3)
		v[numpy.int32(0)] = numpy.float32(5)
		self.assertEqual(v[0], 5)
		self.assertEqual(Vector3i(numpy.int32(1), numpy.int64(2), 3), Vector3i(1, 2, 3))
		self.assertEqual(Matrix3.Identity[numpy.int64(1), numpy.int64(1)], 1)
		self.assertEqual(v * numpy.int64(2), Vector3(10, 4, 6))
		self.assertRaises(TypeError, Vector3i, numpy.float64(1), 2, 3)

	@needsNumpy
	def testNumpyOperands(self):
		v = Vector3(1, 2, 3)
		for s in (numpy.float64(2), numpy.float32(2), numpy.int64(2)):
			r = s * v
			self.assertIsInstance(r, Vector3)
			self.assertEqual(r, Vector3(2, 4, 6))
			self.assertIsInstance(v * s, Vector3)
		self.assertEqual(numpy.array([1, 1, 1]) + v, Vector3(2, 3, 4))
		self.assertEqual(numpy.array([1, 1, 1]) - v, Vector3(0, -1, -2))
		self.assertEqual(v - numpy.array([1, 1, 1]), Vector3(0, 1, 2))
		self.assertIsInstance(numpy.float64(2) * Matrix3.Identity, Matrix3)
		self.assertEqual(Matrix3.Identity * numpy.array([1., 2., 3.]), Vector3(1, 2, 3))

	def testBadArguments(self):
		self.assertRaises(TypeError, Vector3, 1, 2)
		self.assertRaises(TypeError, Vector3, (1, 2))
		self.assertRaises(TypeError, Vector3, (1, 2, 3, 4))
		self.assertRaises(TypeError, Vector3, 'abc')
		self.assertRaises(TypeError, Vector3, ('a', 'b', 'c'))
		self.assertRaises(TypeError, Matrix3, 1, 2, 3, 4)
		self.assertRaises(TypeError, Matrix3, ((1, 2), (3, 4), (5, 6)))
		self.assertRaises(TypeError, Matrix6, *range(35))
		self.assertRaises(TypeError, Matrix6, *(['a'] * 36))
		self.assertRaises(TypeError, Quaternion, 1, 2)

	def testMatrix3(self):
		self.assertEqual(Matrix3(), Matrix3.Zero)  # default is zero
		m = Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9)  # row-major
		self.assertEqual((m[0, 1], m[1, 0], m[2, 2]), (2, 4, 9))
		self.assertEqual(Matrix3(Vector3(1, 2, 3)), Matrix3(1, 0, 0, 0, 2, 0, 0, 0, 3))  # diagonal
		self.assertEqual(Matrix3((1, 2, 3)), Matrix3(1, 0, 0, 0, 2, 0, 0, 0, 3))
		self.assertEqual(Matrix3(Vector3(1, 2, 3), Vector3(4, 5, 6), Vector3(7, 8, 9)), m)  # rows
		self.assertEqual(Matrix3((1, 2, 3), [4, 5, 6], (7, 8, 9)), m)
		self.assertEqual(Matrix3(((1, 2, 3), (4, 5, 6), (7, 8, 9))), m)
		self.assertEqual(Matrix3([[1, 2, 3], [4, 5, 6], [7, 8, 9]]), m)
		self.assertEqual(Matrix3(m), m)
		q = Quaternion((0, 0, 1), math.pi / 2)
		self.assertMatAlmostEqual(Matrix3(q), Matrix3(0, -1, 0, 1, 0, 0, 0, 0, 1))
		self.assertMatAlmostEqual(Matrix3(q), q.toRotationMatrix())

	def testMatrix6(self):
		self.assertEqual(Matrix6(), Matrix6.Zero)
		m = Matrix6(*range(36))
		self.assertEqual(m[0, 1], 1)
		self.assertEqual(m[1, 0], 6)
		self.assertEqual(m[5, 5], 35)
		rows = [Vector6(*range(6 * i, 6 * i + 6)) for i in range(6)]
		self.assertEqual(Matrix6(*rows), m)
		self.assertEqual(Matrix6(*[tuple(r) for r in rows]), m)
		self.assertEqual(Matrix6(m), m)
		self.assertEqual(Matrix6([list(r) for r in rows]), m)
		self.assertEqual(Matrix6(Vector6(1, 2, 3, 4, 5, 6)).diagonal(), Vector6(1, 2, 3, 4, 5, 6))
		ul, ur, ll, lr = Matrix3.Identity, Matrix3.Ones, Matrix3.Zero, 2 * Matrix3.Identity
		b = Matrix6(ul, ur, ll, lr)
		self.assertEqual((b.ul(), b.ur(), b.ll(), b.lr()), (ul, ur, ll, lr))

	def testQuaternion(self):
		q = Quaternion()
		self.assertEqual((q[0], q[1], q[2], q[3]), (0, 0, 0, 1))  # identity, x,y,z,w order
		self.assertEqual(q, Quaternion.Identity)
		a = Quaternion(Vector3(0, 0, 2), 1.)  # axis gets normalized
		self.assertAlmostEqual(a.norm(), 1.)
		self.assertSeqAlmostEqual(a, (0, 0, math.sin(.5), math.cos(.5)))
		self.assertEqual(Quaternion(1., Vector3(0, 0, 2)), a)
		self.assertEqual(Quaternion((0, 0, 2), 1.), a)
		self.assertEqual(Quaternion([0, 0, 2], 1), Quaternion((0, 0, 1), 1))
		self.assertEqual(Quaternion(1, (0, 0, 1)), a)
		w = Quaternion(1, 2, 3, 4)  # w,x,y,z, not normalized
		self.assertEqual((w[0], w[1], w[2], w[3]), (2, 3, 4, 1))
		self.assertEqual((w.w, w.x, w.y, w.z), (1, 2, 3, 4))
		self.assertEqual(Quaternion(w), w)
		self.assertTrue(Quaternion(a.toRotationMatrix()).isApprox(a))
		self.assertTrue(Quaternion(((0, -1, 0), (1, 0, 0), (0, 0, 1))).isApprox(Quaternion((0, 0, 1), math.pi / 2)))
		t = Quaternion(Vector3(1, 0, 0), Vector3(0, 1, 0))  # from two vectors
		self.assertSeqAlmostEqual(t * Vector3(1, 0, 0), (0, 1, 0))

	def testAlignedBox(self):
		b = AlignedBox3((0, 0, 0), (1, 2, 3))
		self.assertEqual(b.min, Vector3(0, 0, 0))
		self.assertEqual(b.max, Vector3(1, 2, 3))
		self.assertEqual((b[0], b[1], b[-1]), (b.min, b.max, b.max))
		self.assertRaises(IndexError, lambda: b[2])
		self.assertTrue(AlignedBox3().empty())
		self.assertFalse(b.empty())
		self.assertEqual(AlignedBox3(b), b)
		b2 = AlignedBox2((0, 0), (2, 3))
		self.assertEqual(b2.volume(), 6)
		self.assertTrue(AlignedBox2().empty())


class TestConversion(Helpers):
	@needsEcho
	def testSequencesToCxx(self):
		self.assertEqual(me.echoVector3((0, 0, 1)), Vector3(0, 0, 1))
		self.assertEqual(me.echoVector3([0, 0, 1]), Vector3(0, 0, 1))
		self.assertEqual(me.echoVector3(Vector3(0, 0, 1)), Vector3(0, 0, 1))
		self.assertEqual(me.echoVector3(Vector3i(0, 0, 1)), Vector3(0, 0, 1))  # int vector is an int sequence
		self.assertEqual(me.vector3Norm((3, 4, 0)), 5)  # by value
		self.assertEqual(me.echoVector2((1, 2)), Vector2(1, 2))
		self.assertEqual(me.echoVector2i([1, 2]), Vector2i(1, 2))
		self.assertEqual(me.echoVector3i((1, 2, 3)), Vector3i(1, 2, 3))
		self.assertEqual(me.echoVector6(range(6)), Vector6(0, 1, 2, 3, 4, 5))
		self.assertEqual(me.echoVector6i(tuple(range(6))), Vector6i(0, 1, 2, 3, 4, 5))
		if hasattr(me, 'echoVector4'):
			self.assertEqual(me.echoVector4((1, 2, 3, 4)), Vector4(1, 2, 3, 4))
		self.assertEqual(me.echoMatrix3(((1, 2, 3), (4, 5, 6), (7, 8, 9))), Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9))
		self.assertEqual(me.echoMatrix3([[1, 0, 0], [0, 1, 0], [0, 0, 1]]), Matrix3.Identity)
		self.assertEqual(me.echoMatrix3(range(9)), Matrix3(*range(9)))  # flat row-major
		self.assertEqual(me.echoMatrix6([[1 if i == j else 0 for j in range(6)] for i in range(6)]), Matrix6.Identity)
		self.assertEqual(me.echoQuaternion(Quaternion.Identity), Quaternion.Identity)

	@needsEcho
	def testRejected(self):
		for bad in ((1, 2), (1, 2, 3, 4), 'abc', None, 3, ('a', 2, 3), {1: 1, 2: 2, 3: 3}):
			self.assertRaises(TypeError, me.echoVector3, bad)
		self.assertRaises(TypeError, me.echoVector3i, (1.5, 2, 3))
		self.assertRaises(TypeError, me.echoVector3i, (1, 2, 2**40))
		self.assertRaises(TypeError, me.echoMatrix3, (1, 2, 3))
		self.assertRaises(TypeError, me.echoMatrix3, ((1, 2, 3), (4, 5, 6)))
		self.assertRaises(TypeError, me.echoQuaternion, (0, 0, 0, 1))  # quaternions: only Quaternion objects

	@needsEcho
	@needsNumpy
	def testNumpyToCxx(self):
		self.assertEqual(me.echoVector3(numpy.array([1., 2., 3.])), Vector3(1, 2, 3))
		self.assertEqual(me.echoVector3(numpy.array([1, 2, 3])), Vector3(1, 2, 3))
		self.assertEqual(me.echoVector3(numpy.array([1, 2, 3], dtype=numpy.float32)), Vector3(1, 2, 3))
		self.assertEqual(me.echoVector3i(numpy.array([1, 2, 3])), Vector3i(1, 2, 3))
		self.assertEqual(me.echoMatrix3(numpy.eye(3)), Matrix3.Identity)
		self.assertRaises(TypeError, me.echoVector3, numpy.eye(3))

	def testSequencesInMethodsAndOperators(self):
		v = Vector3(1, 2, 3)
		self.assertEqual(v.dot((1, 1, 1)), 6)
		self.assertEqual(v.dot([1, 1, 1]), 6)
		self.assertEqual(v.cross((0, 0, 1)), Vector3(2, -1, 0))
		self.assertEqual(v + (1, 1, 1), Vector3(2, 3, 4))
		self.assertEqual(v - [1, 1, 1], Vector3(0, 1, 2))
		self.assertEqual(Matrix3.Identity * (1, 2, 3), Vector3(1, 2, 3))
		self.assertEqual(Matrix3.Identity + ((1, 2, 3), (4, 5, 6), (7, 8, 9)), Matrix3(2, 2, 3, 4, 6, 6, 7, 8, 10))
		self.assertSeqAlmostEqual(Quaternion((0, 0, 1), math.pi / 2) * (1, 0, 0), (0, 1, 0))
		self.assertTrue(AlignedBox3((0, 0, 0), (1, 1, 1)).contains((.5, .5, .5)))

	def testIntsWhereFloatsExpected(self):
		v = Vector3(1, 2, 3)
		self.assertEqual(v * 2, Vector3(2, 4, 6))
		self.assertEqual(v / 2, Vector3(.5, 1, 1.5))
		v[0] = 5
		self.assertEqual(v[0], 5.)
		self.assertEqual(Quaternion((1, 0, 0), 0), Quaternion.Identity)
		self.assertTrue(v.isApprox((5, 2, 3), 1))


class TestStatics(Helpers):
	def testVector3(self):
		self.assertEqual(Vector3.Zero, Vector3(0, 0, 0))
		self.assertEqual(Vector3.Ones, Vector3(1, 1, 1))
		self.assertEqual(Vector3.UnitX, Vector3(1, 0, 0))
		self.assertEqual(Vector3.UnitY, Vector3(0, 1, 0))
		self.assertEqual(Vector3.UnitZ, Vector3(0, 0, 1))
		self.assertEqual(Vector3.Unit(2), Vector3.UnitZ)
		r = Vector3.Random()
		self.assertTrue(all(-1 <= x <= 1 for x in r))

	def testOthers(self):
		self.assertEqual(Vector2.Zero, Vector2(0, 0))
		self.assertEqual(Vector2.Ones, Vector2(1, 1))
		self.assertEqual(Vector2.UnitX, Vector2(1, 0))
		self.assertEqual(Vector2.UnitY, Vector2(0, 1))
		self.assertEqual(Vector6.Zero, Vector6(0, 0, 0, 0, 0, 0))
		self.assertEqual(Vector6.Ones, Vector6(1, 1, 1, 1, 1, 1))
		self.assertEqual(Vector6.Unit(5), Vector6(0, 0, 0, 0, 0, 1))
		self.assertEqual(Vector3i.Zero, Vector3i(0, 0, 0))
		self.assertEqual(Vector3i.UnitZ, Vector3i(0, 0, 1))
		self.assertEqual(Vector2i.Ones, Vector2i(1, 1))
		self.assertEqual(Vector6i.Ones, Vector6i(1, 1, 1, 1, 1, 1))
		self.assertEqual(Matrix3.Zero, Matrix3(0, 0, 0, 0, 0, 0, 0, 0, 0))
		self.assertEqual(Matrix3.Ones, Matrix3(1, 1, 1, 1, 1, 1, 1, 1, 1))
		self.assertEqual(Matrix3.Identity, Matrix3(1, 0, 0, 0, 1, 0, 0, 0, 1))
		self.assertEqual(Matrix6.Zero, Matrix6())
		self.assertEqual(Matrix6.Identity.trace(), 6)
		self.assertEqual(Quaternion.Identity, Quaternion(1, 0, 0, 0))
		if Vector4:
			self.assertEqual(Vector4.UnitW, Vector4(0, 0, 0, 1))

	def testStaticsAreFreshCopies(self):
		z = Vector3.Zero
		z += (1, 1, 1)
		z[0] = 5
		self.assertEqual(Vector3.Zero, Vector3(0, 0, 0))
		i = Matrix3.Identity
		i[0, 0] = 7
		self.assertEqual(Matrix3.Identity[0, 0], 1)

	def testAccessibleFromInstance(self):
		self.assertEqual(Vector3(1, 2, 3).Zero, Vector3.Zero)


class TestIndexing(Helpers):
	def testVector(self):
		v = Vector3(1, 2, 3)
		self.assertEqual((v[0], v[1], v[2]), (1, 2, 3))
		self.assertEqual((v[-1], v[-3]), (3, 1))
		v[1] = 20
		v[-1] = 30
		self.assertEqual(v, Vector3(1, 20, 30))
		for i in (3, -4, 100):
			self.assertRaises(IndexError, lambda: v[i])
			self.assertRaises(IndexError, v.__setitem__, i, 0)
		self.assertEqual(len(v), 3)
		self.assertEqual((len(Vector2()), len(Vector6()), len(Vector6i()), len(Matrix3()), len(Matrix6()), len(Quaternion())), (2, 6, 6, 3, 6, 4))
		self.assertEqual(Vector6(1, 2, 3, 4, 5, 6)[5], 6)
		i = Vector3i(1, 2, 3)
		i[0] = 7
		self.assertEqual(i[-3], 7)
		self.assertRaises(IndexError, lambda: i[3])

	def testIteration(self):
		v = Vector3(1, 2, 3)
		self.assertEqual(list(v), [1, 2, 3])
		self.assertEqual(tuple(v), (1, 2, 3))
		x, y, z = v
		self.assertEqual((x, y, z), (1, 2, 3))
		self.assertEqual([a for a in Vector6i(1, 2, 3, 4, 5, 6)], [1, 2, 3, 4, 5, 6])
		self.assertEqual(sum(Vector2(1, 2)), 3)
		r0, r1, r2 = Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9)
		self.assertEqual(r1, Vector3(4, 5, 6))
		self.assertEqual(list(Quaternion()), [0, 0, 0, 1])
		self.assertIn(2., Vector3(1, 2, 3))

	def testMatrix(self):
		m = Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9)
		self.assertEqual(m[0, 2], 3)
		self.assertEqual(m[-1, -1], 9)
		self.assertEqual(m[-3, 1], 2)
		self.assertEqual(m[1], Vector3(4, 5, 6))
		self.assertIsInstance(m[1], Vector3)
		self.assertEqual(m[-1], Vector3(7, 8, 9))
		m[0, 0] = 10
		m[-1, 0] = 70
		self.assertEqual((m[0, 0], m[2, 0]), (10, 70))
		m[1] = (40, 50, 60)
		self.assertEqual(m[1], Vector3(40, 50, 60))
		m[2] = Vector3(0, 0, 0)
		self.assertEqual(m.row(2), Vector3.Zero)
		for bad in ((3, 0), (0, 3), (-4, 0), 3, -4):
			self.assertRaises(IndexError, lambda: m[bad])
		self.assertRaises(TypeError, lambda: m['a'])
		self.assertRaises(TypeError, lambda: m[0, 1, 2])
		self.assertRaises(TypeError, m.__setitem__, 0, 5)
		m6 = Matrix6()
		m6[5, 5] = 1
		m6[0] = Vector6.Ones
		self.assertEqual(m6[-1, -1], 1)
		self.assertEqual(m6[0], Vector6.Ones)

	def testQuaternion(self):
		q = Quaternion(4, 1, 2, 3)  # w,x,y,z
		self.assertEqual((q[0], q[1], q[2], q[3]), (1, 2, 3, 4))  # x,y,z,w
		self.assertEqual(q[-1], 4)
		q[3] = 5
		self.assertEqual(q.w, 5)
		q.x = 9
		self.assertEqual(q[0], 9)
		self.assertRaises(IndexError, lambda: q[4])

	def testAlignedBox(self):
		b = AlignedBox3((0, 0, 0), (1, 1, 1))
		b[1] = (2, 2, 2)
		b[0] = Vector3(-1, -1, -1)
		self.assertEqual(b, AlignedBox3((-1, -1, -1), (2, 2, 2)))
		b.min = (0, 0, 0)
		self.assertEqual(b.min, Vector3.Zero)
		b.max[0] = 5  # min/max are references into the box
		self.assertEqual(b.max, Vector3(5, 2, 2))
		mx = b.max
		del b
		self.assertEqual(mx, Vector3(5, 2, 2))  # the reference keeps the box alive


class TestArithmetic(Helpers):
	def testVector(self):
		a, b = Vector3(1, 2, 3), Vector3(4, 5, 6)
		self.assertEqual(a + b, Vector3(5, 7, 9))
		self.assertEqual(b - a, Vector3(3, 3, 3))
		self.assertEqual(-a, Vector3(-1, -2, -3))
		self.assertEqual(a * 2, Vector3(2, 4, 6))
		self.assertEqual(2 * a, Vector3(2, 4, 6))
		self.assertEqual(a * .5, Vector3(.5, 1, 1.5))
		self.assertEqual(a / 2, Vector3(.5, 1, 1.5))
		self.assertRaises(TypeError, lambda: a * b)  # no vector*vector: use dot
		self.assertRaises(TypeError, lambda: a / b)
		self.assertRaises(TypeError, lambda: a + 1)
		self.assertEqual(Vector2(1, 2) + Vector2(1, 1), Vector2(2, 3))
		self.assertEqual(Vector6.Ones * 3 - Vector6.Ones, 2 * Vector6.Ones)
		self.assertEqual(Vector3i(1, 2, 3) * 2 + Vector3i(1, 1, 1), Vector3i(3, 5, 7))
		self.assertEqual(-Vector2i(1, 2), Vector2i(-1, -2))
		self.assertEqual(3 * Vector6i.Ones, Vector6i(3, 3, 3, 3, 3, 3))

	def testInPlace(self):
		v = Vector3(1, 2, 3)
		orig = v
		v += Vector3(1, 1, 1)
		v -= (0, 0, 1)
		v *= 2
		v /= 4
		self.assertIs(v, orig)
		self.assertEqual(v, Vector3(1, 1.5, 1.5))
		m = Matrix3.Identity
		om = m
		m += Matrix3.Identity
		m *= 2
		m -= Matrix3.Identity
		m /= 3
		m *= Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9)
		self.assertIs(m, om)
		self.assertEqual(m, Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9))
		i = Vector3i(1, 2, 3)
		i += (1, 1, 1)
		i *= 2
		self.assertEqual(i, Vector3i(4, 6, 8))
		q = Quaternion((0, 0, 1), .5)
		oq = q
		q *= Quaternion((0, 0, 1), .25)
		self.assertIs(q, oq)
		self.assertTrue(q.isApprox(Quaternion((0, 0, 1), .75)))

	def testMatrix(self):
		m = Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9)
		self.assertEqual(m * Vector3(1, 0, 0), Vector3(1, 4, 7))
		self.assertEqual(m * Matrix3.Identity, m)
		self.assertEqual(m * m, Matrix3(30, 36, 42, 66, 81, 96, 102, 126, 150))
		self.assertEqual(m + m, 2 * m)
		self.assertEqual(m - m, Matrix3.Zero)
		self.assertEqual(-m, m * -1)
		self.assertEqual(m / 2, m * .5)
		self.assertRaises(TypeError, lambda: Vector3(1, 2, 3) * m)
		m6 = Matrix6(*range(36))
		self.assertEqual(m6 * Vector6.Unit(0), m6.col(0))
		self.assertEqual(Matrix6.Identity * m6, m6)
		self.assertEqual(m6 + m6, 2 * m6)

	def testQuaternion(self):
		a = Quaternion((0, 0, 1), math.pi / 4)
		b = a * a
		self.assertTrue(b.isApprox(Quaternion((0, 0, 1), math.pi / 2)))
		self.assertSeqAlmostEqual(b * Vector3(1, 0, 0), (0, 1, 0))
		self.assertSeqAlmostEqual(b.Rotate(Vector3(1, 0, 0)), (0, 1, 0))
		self.assertSeqAlmostEqual(b.toRotationMatrix() * Vector3(1, 2, 3), b * Vector3(1, 2, 3))

	def testEquality(self):
		self.assertTrue(Vector3(1, 2, 3) == Vector3(1, 2, 3))
		self.assertFalse(Vector3(1, 2, 3) != Vector3(1, 2, 3))
		self.assertTrue(Vector3(1, 2, 3) != Vector3(1, 2, 3 + 1e-15))  # exact
		self.assertFalse(Vector3(1, 2, 3) == Vector3(1, 2, 3 + 1e-15))
		self.assertFalse(Vector3(1, 2, 3) == None)
		self.assertTrue(Vector3(1, 2, 3) != 'x')
		self.assertEqual(Matrix3.Identity, Matrix3(1, 0, 0, 0, 1, 0, 0, 0, 1))
		self.assertNotEqual(Matrix3.Identity, Matrix3.Zero)
		self.assertNotEqual(Quaternion(1, 0, 0, 0), Quaternion(0, 1, 0, 0))
		self.assertNotEqual(Vector3i(1, 2, 3), Vector3i(1, 2, 4))
		self.assertEqual(AlignedBox3((0, 0, 0), (1, 1, 1)), AlignedBox3((0, 0, 0), (1, 1, 1)))
		self.assertNotEqual(AlignedBox3((0, 0, 0), (1, 1, 1)), AlignedBox3((0, 0, 0), (1, 1, 2)))
		self.assertIn(Vector3(0, 0, 1), [Vector3.UnitX, Vector3.UnitZ])

	def testUnhashable(self):
		for o in (Vector3(), Vector3i(), Matrix3(), Quaternion(), AlignedBox3()):
			self.assertRaises(TypeError, hash, o)

	def testSum(self):
		vs = [Vector3(1, 2, 3), Vector3(4, 5, 6), Vector3(1, 1, 1)]
		self.assertEqual(sum(vs, Vector3.Zero), Vector3(6, 8, 10))
		self.assertEqual(Vector3.Zero, Vector3(0, 0, 0))
		self.assertEqual(sum([Matrix3.Identity] * 3, Matrix3.Zero), 3 * Matrix3.Identity)
		self.assertEqual(sum([Vector2(1, 1)] * 4, Vector2.Zero), Vector2(4, 4))
		self.assertEqual(sum([Vector6.Ones] * 2, Vector6.Zero), 2 * Vector6.Ones)
		self.assertEqual(sum([Vector3i(1, 2, 3)] * 2, Vector3i.Zero), Vector3i(2, 4, 6))


class TestVectorMethods(Helpers):
	def testNorms(self):
		v = Vector3(3, 4, 0)
		self.assertEqual(v.norm(), 5)
		self.assertEqual(v.squaredNorm(), 25)
		n = v.normalized()
		self.assertSeqAlmostEqual(n, Vector3(.6, .8, 0), 15)
		self.assertEqual(v, Vector3(3, 4, 0))
		self.assertIsNone(v.normalize())
		self.assertAlmostEqual(v.norm(), 1)
		self.assertEqual(Vector2(3, 4).norm(), 5)
		self.assertAlmostEqual(Vector6.Ones.norm(), math.sqrt(6))
		self.assertEqual(Vector3i(1, 2, 3).squaredNorm(), 14)

	def testProducts(self):
		a, b = Vector3(1, 2, 3), Vector3(4, 5, 6)
		self.assertEqual(a.dot(b), 32)
		self.assertEqual(a.cross(b), Vector3(-3, 6, -3))
		self.assertEqual(Vector3.UnitX.cross(Vector3.UnitY), Vector3.UnitZ)
		o = a.outer(b)
		self.assertIsInstance(o, Matrix3)
		self.assertEqual(o, Matrix3(4, 5, 6, 8, 10, 12, 12, 15, 18))
		self.assertEqual(a.asDiagonal(), Matrix3(1, 0, 0, 0, 2, 0, 0, 0, 3))
		self.assertIsInstance(Vector6.Ones.outer(Vector6.Ones), Matrix6)
		self.assertEqual(Vector6(1, 2, 3, 4, 5, 6).asDiagonal().diagonal(), Vector6(1, 2, 3, 4, 5, 6))
		self.assertEqual(Vector2(1, 2).dot(Vector2(3, 4)), 11)
		self.assertEqual(Vector6.Ones.dot(Vector6.Ones), 6)
		self.assertEqual(Vector3i(1, 2, 3).dot(Vector3i(1, 1, 1)), 6)
		self.assertEqual(Vector3i(1, 0, 0).cross(Vector3i(0, 1, 0)), Vector3i(0, 0, 1))
		self.assertEqual(a.cwiseProduct(b), Vector3(4, 10, 18))
		self.assertEqual(Vector3(1, 5, 3).cwiseMax((2, 2, 2)), Vector3(2, 5, 3))
		self.assertEqual(Vector3(1, 5, 3).cwiseMin((2, 2, 2)), Vector3(1, 2, 2))
		self.assertEqual(Vector3(-1, 5, -3).cwiseAbs(), Vector3(1, 5, 3))

	def testReductions(self):
		v = Vector3(-4, 1, 3)
		self.assertEqual(v.maxAbsCoeff(), 4)
		self.assertEqual(v.minCoeff(), -4)
		self.assertEqual(v.maxCoeff(), 3)
		self.assertEqual(v.sum(), 0)
		self.assertEqual(v.prod(), -12)
		self.assertEqual(Vector3(1, 2, 6).mean(), 3)
		self.assertEqual(Vector6(1, 2, 3, 4, 5, 6).sum(), 21)
		i = Vector3i(-5, 2, 3)
		self.assertEqual((i.maxAbsCoeff(), i.minCoeff(), i.maxCoeff(), i.sum(), i.prod()), (5, -5, 3, 0, -30))
		self.assertIsInstance(i.sum(), int)

	def testPrunedIsApprox(self):
		v = Vector3(1, 1e-7, -1e-8)
		self.assertEqual(v.pruned(), Vector3(1, 0, 0))
		self.assertEqual(v.pruned(1e-7), Vector3(1, 1e-7, 0))
		self.assertEqual(v.pruned(absTol=1e-9), v)
		self.assertTrue(Vector3(1, 2, 3).isApprox(Vector3(1, 2, 3 + 1e-14)))
		self.assertFalse(Vector3(1, 2, 3).isApprox(Vector3(1, 2, 3.1)))
		self.assertTrue(Vector3(1, 2, 3).isApprox(Vector3(1, 2, 3.1), .1))
		self.assertTrue(Vector3(1, 2, 3).isApprox(Vector3(1, 2, 3.1), prec=.1))

	def testSwizzleHeadTail(self):
		v = Vector3(1, 2, 3)
		self.assertEqual((v.xy(), v.yz(), v.zx()), (Vector2(1, 2), Vector2(2, 3), Vector2(3, 1)))
		s = Vector6(1, 2, 3, 4, 5, 6)
		self.assertEqual((s.head(), s.tail()), (Vector3(1, 2, 3), Vector3(4, 5, 6)))

	def testVoigt(self):
		m = Matrix3(1, 6, 5, 6, 2, 4, 5, 4, 3)
		self.assertEqual(m.toVoigt(), Vector6(1, 2, 3, 4, 5, 6))
		self.assertEqual(m.toVoigt(strain=True), Vector6(1, 2, 3, 8, 10, 12))
		self.assertEqual(Vector6(1, 2, 3, 4, 5, 6).toSymmTensor(), m)
		self.assertEqual(Vector6(1, 2, 3, 8, 10, 12).toSymmTensor(strain=True), m)


class TestMatrixMethods(Helpers):
	def testBasics(self):
		m = Matrix3(2, 0, 1, 1, 3, 0, 0, 1, 4)
		self.assertEqual(m.trace(), 9)
		self.assertEqual(m.transpose(), Matrix3(2, 1, 0, 0, 3, 1, 1, 0, 4))
		self.assertAlmostEqual(m.determinant(), 25)
		self.assertMatAlmostEqual(m * m.inverse(), Matrix3.Identity)
		self.assertEqual(m.diagonal(), Vector3(2, 3, 4))
		self.assertEqual(m.row(1), Vector3(1, 3, 0))
		self.assertEqual(m.col(1), Vector3(0, 3, 1))
		self.assertEqual(m.col(-1), Vector3(1, 0, 4))
		self.assertRaises(IndexError, m.row, 3)
		self.assertAlmostEqual(m.norm(), math.sqrt(32))
		self.assertEqual(m.squaredNorm(), 32)
		self.assertEqual(Matrix3(1, -7, 0, 0, 0, 0, 0, 0, 0).maxAbsCoeff(), 7)
		self.assertEqual(m.sum(), 12)
		self.assertEqual(Matrix3(1, 1e-9, 0, 0, 1, 0, 0, 0, 1).pruned(), Matrix3.Identity)
		self.assertTrue(m.isApprox(m + Matrix3.Identity * 1e-14))
		self.assertFalse(m.isApprox(m + Matrix3.Identity * 1e-3))
		self.assertEqual((m.rows(), m.cols()), (3, 3))

	def testSpectral(self):
		m = Matrix3(4, 1, 0, 1, 3, 1, 0, 1, 2)
		vecs, vals = m.spectralDecomposition()
		self.assertIsInstance(vecs, Matrix3)
		self.assertIsInstance(vals, Vector3)
		self.assertMatAlmostEqual(vecs * vals.asDiagonal() * vecs.transpose(), m)
		for i in range(3):
			self.assertSeqAlmostEqual(m * vecs.col(i), vals[i] * vecs.col(i))
		self.assertSeqAlmostEqual(Matrix3(Vector3(3, 1, 2)).spectralDecomposition()[1], (1, 2, 3))

	def testPolar(self):
		m = Matrix3(1, 2, 0, 0, 1, 0, .5, 0, 2)
		u, p = m.polarDecomposition()
		self.assertMatAlmostEqual(u * p, m)
		self.assertMatAlmostEqual(u * u.transpose(), Matrix3.Identity)
		self.assertMatAlmostEqual(p, p.transpose())
		self.assertTrue(all(x >= -1e-12 for x in p.spectralDecomposition()[1]))
		r = Quaternion((1, 2, 3), .7).toRotationMatrix()
		u, p = (r * Matrix3(Vector3(1, 2, 3))).polarDecomposition()
		self.assertMatAlmostEqual(u, r)

	def testSvd(self):
		m = Matrix3(1, 2, 0, 0, 1, 0, .5, 0, 2)
		u, s, v = m.svd()
		self.assertIsInstance(s, Vector3)
		self.assertMatAlmostEqual(u * s.asDiagonal() * v.transpose(), m)
		self.assertTrue(s[0] >= s[1] >= s[2] >= 0)

	def testMatrix6(self):
		m = Matrix6(*range(36))
		self.assertEqual(m.trace(), sum(7 * i for i in range(6)))
		self.assertEqual(m.transpose()[0, 1], 6)
		self.assertEqual(m.diagonal(), Vector6(0, 7, 14, 21, 28, 35))
		self.assertEqual(m.row(1), Vector6(6, 7, 8, 9, 10, 11))
		self.assertEqual(m.col(1), Vector6(1, 7, 13, 19, 25, 31))
		self.assertEqual(m.maxAbsCoeff(), 35)
		self.assertEqual(m.sum(), 630)
		self.assertAlmostEqual(m.determinant(), 0, places=6)
		d = Matrix6(Vector6(1, 2, 3, 4, 5, 6))
		self.assertAlmostEqual(d.determinant(), 720)
		self.assertMatAlmostEqual(d * d.inverse(), Matrix6.Identity)
		self.assertAlmostEqual(Matrix6.Identity.norm(), math.sqrt(6))
		self.assertTrue(Matrix6.Identity.isApprox(Matrix6.Identity))
		self.assertEqual(Matrix6(Vector6(1, 1e-9, 1, 1, 1, 1)).pruned(), Matrix6(Vector6(1, 0, 1, 1, 1, 1)))


class TestQuaternionMethods(Helpers):
	def testAxisAngle(self):
		q = Quaternion((0, 0, 3), .5)
		axis, angle = q.toAxisAngle()
		self.assertIsInstance(axis, Vector3)
		self.assertSeqAlmostEqual(axis, (0, 0, 1))
		self.assertAlmostEqual(angle, .5)
		angle2, axis2 = q.toAngleAxis()
		self.assertEqual((angle2, axis2), (angle, axis))
		self.assertEqual(Quaternion.Identity.toAxisAngle(), (Vector3(1, 0, 0), 0))

	def testAlgebra(self):
		q = Quaternion((1, 2, 3), .8)
		self.assertTrue((q * q.conjugate()).isApprox(Quaternion.Identity))
		self.assertTrue((q * q.inverse()).isApprox(Quaternion.Identity))
		self.assertTrue(q.conjugate().isApprox(q.inverse()))
		self.assertAlmostEqual(q.norm(), 1)
		r = Quaternion(2, 0, 0, 0)
		self.assertEqual(r.norm(), 2)
		self.assertEqual(r.normalized(), Quaternion.Identity)
		self.assertEqual(r.norm(), 2)
		self.assertIsNone(r.normalize())
		self.assertEqual(r, Quaternion.Identity)
		self.assertAlmostEqual(q.dot(q), 1)

	def testSlerpDistance(self):
		a, b = Quaternion.Identity, Quaternion((0, 0, 1), 1.)
		self.assertTrue(a.slerp(.5, b).isApprox(Quaternion((0, 0, 1), .5)))
		self.assertTrue(a.slerp(t=.25, other=b).isApprox(Quaternion((0, 0, 1), .25)))
		self.assertAlmostEqual(a.angularDistance(b), 1)
		self.assertAlmostEqual(b.angularDistance(b), 0)

	def testRotation(self):
		q = Quaternion((0, 0, 1), math.pi / 2)
		self.assertMatAlmostEqual(q.toRotationMatrix(), Matrix3(0, -1, 0, 1, 0, 0, 0, 0, 1))
		self.assertSeqAlmostEqual(q.Rotate((1, 0, 0)), (0, 1, 0))
		q2 = Quaternion()
		q2.setFromTwoVectors((1, 0, 0), (0, 0, 5))
		self.assertSeqAlmostEqual(q2 * Vector3(1, 0, 0), (0, 0, 1))


class TestAlignedBoxMethods(Helpers):
	def testMethods(self):
		b = AlignedBox3((0, 0, 0), (2, 4, 6))
		self.assertEqual(b.volume(), 48)
		self.assertEqual(b.center(), Vector3(1, 2, 3))
		self.assertEqual(b.sizes(), Vector3(2, 4, 6))
		self.assertTrue(b.contains(Vector3(1, 1, 1)))
		self.assertTrue(b.contains((2, 4, 6)))
		self.assertFalse(b.contains((3, 1, 1)))
		self.assertTrue(b.contains(AlignedBox3((1, 1, 1), (2, 2, 2))))
		self.assertFalse(b.contains(AlignedBox3((1, 1, 1), (3, 2, 2))))
		c = AlignedBox3((1, 1, 1), (3, 3, 3))
		self.assertEqual(b.intersection(c), AlignedBox3((1, 1, 1), (2, 3, 3)))
		self.assertEqual(b.merged(c), AlignedBox3((0, 0, 0), (3, 4, 6)))
		self.assertEqual(b, AlignedBox3((0, 0, 0), (2, 4, 6)))  # not modified
		self.assertTrue(b.intersection(AlignedBox3((5, 5, 10), (6, 6, 11))).empty())
		e = AlignedBox3()
		self.assertIsNone(e.extend((1, 2, 3)))
		self.assertEqual(e, AlignedBox3((1, 2, 3), (1, 2, 3)))
		e.extend(Vector3(-1, 0, 5))
		self.assertEqual(e, AlignedBox3((-1, 0, 3), (1, 2, 5)))
		e.extend(AlignedBox3((0, 0, 0), (10, 0, 0)))
		self.assertEqual(e.max, Vector3(10, 2, 5))
		self.assertEqual(len(e), 2)
		mn, mx = e
		self.assertEqual(mn, e.min)

	def testBox2(self):
		b = AlignedBox2((0, 0), (2, 2))
		self.assertEqual(b.center(), Vector2(1, 1))
		self.assertEqual(b.sizes(), Vector2(2, 2))
		self.assertTrue(b.contains((1, 1)))
		b.extend((3, -1))
		self.assertEqual(b, AlignedBox2((0, -1), (3, 2)))
		self.assertEqual(b.merged(AlignedBox2((5, 5), (6, 6))).max, Vector2(6, 6))


class TestDocumentedMembers(Helpers):
	"""Members the reference (§2.4.9) documents that were missing (issue 15)."""

	def testDecompositionsUnderTheirNames(self):
		for M, n in ((Matrix3, 3), (Matrix6, 6)):
			m = M.Identity * 2
			for i in range(n):
				for j in range(n):
					if i != j:
						m[i, j] = m[j, i] = 1. / (1 + i + j)  # symmetric
			V, l = m.selfAdjointEigenDecomposition()
			D = M.Zero
			for i in range(n):
				D[i, i] = l[i]
			self.assertLess((V * D * V.transpose() - m).maxAbsCoeff(), 1e-12)
			self.assertLess((V * V.transpose() - M.Identity).maxAbsCoeff(), 1e-12)
			self.assertEqual(m.spectralDecomposition()[1], l)
			U, S, W = m.jacobiSVD()
			for i in range(n):
				D[i, i] = S[i]
			self.assertLess((U * D * W.transpose() - m).maxAbsCoeff(), 1e-12)
			self.assertEqual(m.svd()[1], S)
			m[0, 1] = 3  # (not symmetric)
			U, P = m.computeUnitaryPositive()
			self.assertLess((U * P - m).maxAbsCoeff(), 1e-12)
			self.assertLess((U * U.transpose() - M.Identity).maxAbsCoeff(), 1e-12)
			self.assertLess((P - P.transpose()).maxAbsCoeff(), 1e-12)
			self.assertGreater(min(P.selfAdjointEigenDecomposition()[1]), -1e-12)
			self.assertEqual(m.polarDecomposition()[1], P)

	def testVectorIdentity(self):
		self.assertEqual(Vector3.Identity, Vector3(1, 0, 0))
		self.assertEqual(Vector2.Identity, Vector2(1, 0))
		self.assertEqual(Vector6i.Identity, Vector6i(1, 0, 0, 0, 0, 0))

	def testIntegerVectorMeanAndIsApprox(self):
		self.assertEqual(Vector3i(1, 2, 4).mean(), 2)
		self.assertTrue(Vector3i(1, 2, 3).isApprox(Vector3i(1, 2, 3)))
		self.assertFalse(Vector3i(1, 2, 3).isApprox(Vector3i(1, 2, 4)))
		self.assertTrue(Vector3i(10, 0, 0).isApprox(Vector3i(11, 0, 0), 1))

	def testQuaternionRotationVector(self):
		q = Quaternion(Vector3(1, 2, 2) / 3., .5)
		self.assertLess((q.toRotationVector() - Vector3(1, 2, 2) / 3. * .5).norm(), 1e-15)

	def testBoxClamp(self):
		b = AlignedBox3((0, 0, 0), (2, 2, 2))
		self.assertIsNone(b.clamp(AlignedBox3((1, 1, 1), (3, 3, 3))))
		self.assertEqual((b.min, b.max), (Vector3(1, 1, 1), Vector3(2, 2, 2)))
		b2 = AlignedBox2((0, 0), (1, 1))
		b2.clamp(AlignedBox2((.5, -1), (2, .5)))
		self.assertEqual((b2.min, b2.max), (Vector2(.5, 0), Vector2(1, .5)))


class TestRepr(Helpers):
	def testVectors(self):
		self.assertEqual(repr(Vector3(0, 0, 2)), 'Vector3(0,0,2)')
		self.assertEqual(repr(Vector3(0.1, 1e-5, 3.5)), 'Vector3(0.1,1e-05,3.5)')
		self.assertEqual(repr(Vector3(-1.5, 1e20, 1 / 3.)), 'Vector3(-1.5,1e+20,%r)' % (1 / 3.))
		self.assertEqual(repr(Vector3(1000000, 0, 0)), 'Vector3(1000000,0,0)')
		self.assertEqual(str(Vector3(1, 2, 3)), 'Vector3(1,2,3)')
		self.assertEqual(repr(Vector2(1, 2)), 'Vector2(1,2)')
		self.assertEqual(repr(Vector6(1, 2, 3, 4, 5, 6.5)), 'Vector6(1,2,3,4,5,6.5)')
		self.assertEqual(repr(Vector3i(1, 2, 3)), 'Vector3i(1,2,3)')
		self.assertEqual(repr(Vector2i(-1, 2)), 'Vector2i(-1,2)')
		self.assertEqual(repr(Vector6i(1, 2, 3, 4, 5, 6)), 'Vector6i(1,2,3,4,5,6)')
		if Vector4:
			self.assertEqual(repr(Vector4(1, 2, 3, 4)), 'Vector4(1,2,3,4)')

	def testMatrices(self):
		self.assertEqual(repr(Matrix3.Identity), 'Matrix3(1,0,0, 0,1,0, 0,0,1)')
		self.assertEqual(str(Matrix3(1, 2, 3, 4, 5, 6, 7, 8, 9.5)), 'Matrix3(1,2,3, 4,5,6, 7,8,9.5)')
		self.assertEqual(repr(Matrix6.Identity), 'Matrix6(' + ', '.join(','.join('1' if i == j else '0' for j in range(6)) for i in range(6)) + ')')

	def testQuaternionBox(self):
		self.assertEqual(repr(Quaternion()), 'Quaternion((1,0,0),0)')
		self.assertEqual(repr(Quaternion((0, 0, 1), .5)), 'Quaternion((0,0,1),0.5)')
		self.assertEqual(repr(AlignedBox3((0, 0, 0), (1, 1, 1))), 'AlignedBox3((0,0,0), (1,1,1))')
		self.assertEqual(repr(AlignedBox2((0, 0.5), (1, 1))), 'AlignedBox2((0,0.5), (1,1))')

	def testEvalRoundTrip(self):
		ns = dict((n, getattr(me, n)) for n in dir(me))
		for o in (Vector2(.1, .2), Vector3(1 / 3., 1e-300, -7), Vector6(*range(6)), Vector3i(1, -2, 3), Vector2i(4, 5), Vector6i(*range(6)), Matrix3(*[i / 7. for i in range(9)]), Matrix6(*range(36)), AlignedBox3((0, 0, 0), (1, 2, 3)), AlignedBox2((0, 0), (.1, .2))):
			self.assertEqual(eval(repr(o), ns), o)
		q = Quaternion((1, 2, 3), .7)
		self.assertTrue(eval(repr(q), ns).isApprox(q))

	def testSubclassName(self):
		class MyVec(Vector3):
			pass

		v = MyVec(1, 2, 3)
		self.assertEqual(repr(v), 'MyVec(1,2,3)')
		self.assertEqual(v + v, Vector3(2, 4, 6))


class TestPickle(Helpers):
	objects = [Vector2(1, .5), Vector2i(1, 2), Vector3(1 / 3., 2, 1e-300), Vector3i(-1, 2, 3), Vector6(*[i / 3. for i in range(6)]), Vector6i(*range(6)), Matrix3(*[i / 7. for i in range(9)]), Matrix6(*[i / 7. for i in range(36)]), Quaternion(.1, .2, .3, .4), Quaternion((1, 2, 3), .7), AlignedBox3((0, 0, 0), (1 / 3., 2, 3)), AlignedBox3(), AlignedBox2((0, 0), (1, 2))]
	if Vector4:
		objects.append(Vector4(1, 2, 3, 1 / 3.))

	def testPickle(self):
		for o in self.objects:
			for proto in range(pickle.HIGHEST_PROTOCOL + 1):
				p = pickle.loads(pickle.dumps(o, proto))
				self.assertIs(type(p), type(o))
				self.assertRealEqual(p, o)

	def testCopy(self):
		for o in self.objects:
			for c in (copy.copy(o), copy.deepcopy(o)):
				self.assertIs(type(c), type(o))
				self.assertRealEqual(c, o)
				self.assertIsNot(c, o)
		v = Vector3(1, 2, 3)
		c = copy.deepcopy(v)
		c[0] = 9
		self.assertEqual(v[0], 1)
		nested = copy.deepcopy({'a': [Vector3(1, 2, 3), Matrix3.Identity]})
		self.assertEqual(nested['a'][1], Matrix3.Identity)


if __name__ == '__main__':
	unittest.main()
