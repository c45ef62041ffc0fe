"""The small modules of §2.4: yade.math, yade.log, yade.libVersions, yade.config, yade.linterpolation, yade.post2d,
yade.bodiesHandling and yade.timing, against the documentation's examples, formulas and values."""
import contextlib
import fractions
import importlib.util
import io
import math
import os
import struct
import sys
import tempfile
import unittest
import warnings

import mpmath
import numpy

import yade
from yade import O, config, utils, wrapper
from yade.minieigenHP import Quaternion, Vector3
from yade.wrapper import (Bo1_Sphere_Aabb, ForceResetter, Ig2_Sphere_Sphere_ScGeom, InsertionSortCollider, InteractionLoop,
                          Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack, NewtonIntegrator)

# the documentation's example: mth.HP1.getDecomposedReal(1.23)['bits']
_BITS_1_23 = '10011101011100001010001111010111000010100011110101110'


def _loadMathAt(realType):
    """(yade._math, yade.math) as they are in a build whose Real is *realType*: both modules executed again with the
    precision fields of yade.config set for it (the modules of this build are left as they are)."""
    saved = {k: getattr(config, k) for k in ('realType', 'highPrecisionBits', 'highPrecisionDecimalPlaces', '_maxExponent',
                                             '_minExponent', 'highPrecisionName', 'highPrecisionMpmath')}
    savedMod, savedPrec = sys.modules['yade._math'], mpmath.mp.prec
    try:  # (math.py takes yade._math from the package's attribute)
        config.realType = realType
        (config.highPrecisionBits, config.highPrecisionDecimalPlaces, config._maxExponent, config._minExponent,
         config.highPrecisionName) = config._PRECISIONS[realType]
        config.highPrecisionMpmath = realType != 'double'
        mods = []
        for name in ('_math', 'math'):
            spec = importlib.util.spec_from_file_location('yade.' + name, os.path.join(os.path.dirname(yade.__file__), name + '.py'))
            m = importlib.util.module_from_spec(spec)
            if name == '_math':
                sys.modules['yade._math'] = yade._math = m  # what math.py imports
            spec.loader.exec_module(m)
            m._testPrecAfterImport = mpmath.mp.prec
            mods.append(m)
        return mods
    finally:
        for k, v in saved.items():
            setattr(config, k, v)
        sys.modules['yade._math'] = yade._math = savedMod
        mpmath.mp.prec = savedPrec


def _twoSpheresInContact():
    """A new scene: two overlapping spheres and the engines of a DEM step."""
    O.reset()
    O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((0, 0, 1.9), 1)])
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
                 InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
                 NewtonIntegrator()]
    O.dt = 1e-6


# every function and class §2.4.8 lists (yade.math and yade._math)
_DOCUMENTED_MATH = '''Catalan Euler Log2 Pi RealHPConfig Var abs acos acosh arg asin asinh atan atan2 atanh cbrt ceil conj cos cosh
cylBesselJ dummy_precision epsilon erf erfc exp exp2 expm1 fabs factorial floor fma fmod frexp fromBits getDecomposedReal
getDemangledName getDemangledNameComplex getEigenFlags getEigenStorageOrders getFloatDistanceULP getRawBits getRealHPErrors
highest hypot ilogb imag isApprox isApproxOrLessThan isEqualFuzzy isMuchSmallerThan isThisSystemLittleEndian isfinite
isinf isnan laguerre ldexp lgamma log log10 log1p log2 logb lowest max min modf polar pow proj random real remainder remquo
rint round roundTrip sgn sign sin sinh smallest_positive sphericalHarmonic sqrt squaredNorm tan tanh testArray
testConstants testLoopRealHP tgamma toDouble toHP1 toInt toLong toLongDouble trunc'''.split()
_DOCUMENTED_MATH_PY = 'Real Real1 degrees degreesHP1 getRealHPCppDigits10 getRealHPPythonDigits10 linspace needsMpmathAtN radians radiansHP1 usesHP HP1'.split()


class TestMathDouble(unittest.TestCase):
    """yade.math in this build (Real = double: every result a Python float)."""

    @classmethod
    def setUpClass(cls):
        import yade.math
        cls.m = yade.math
        if wrapper._realType() != 'double':
            raise unittest.SkipTest('the build is not double: TestMathPrecisions covers it')

    def testEveryDocumentedNameExists(self):
        m = self.m
        import yade._math
        for name in _DOCUMENTED_MATH:
            self.assertTrue(hasattr(yade._math, name) and hasattr(m, name) and hasattr(m.HP1, name), name)
            self.assertIn(name, m.__all__)
        for name in _DOCUMENTED_MATH_PY:
            self.assertTrue(hasattr(m, name), name)
        for name in ('getDigits10', 'getDigits2', 'getSupportedByEigenCgal', 'getSupportedByMinieigen', 'extraStringDigits10',
                     'isFloat128Broken', 'isEnabledRealHP', 'isFloat128Present', 'workaroundSlowBoostBinFloat'):
            self.assertTrue(hasattr(m.RealHPConfig, name), name)
        for name in ('AddCost', 'ComplexAddCost', 'ComplexMulCost', 'ComplexReadCost', 'IsComplex', 'IsInteger', 'IsSigned',
                     'MulCost', 'ReadCost', 'RequireInitialization', 'toHP1', 'Var'):
            self.assertTrue(hasattr(m.HP1, name), name)

    def testDocumentedDecomposition(self):
        m = self.m
        d = m.HP1.getDecomposedReal(1.23)
        self.assertEqual(d['bits'], _BITS_1_23)
        self.assertEqual((d['sign'], d['exp'], d['fpclassify']), (1, 1, 'FP_NORMAL'))
        self.assertEqual(m.fromBits(d['bits'], d['exp'], d['sign']), 1.23)
        self.assertEqual(m.fromBits('1', 0), .5)
        self.assertEqual(m.fromBits('11', 3, -1), -6.)
        self.assertEqual(m.getDecomposedReal(0.)['fpclassify'], 'FP_ZERO')
        self.assertEqual(m.getDecomposedReal(1e-310)['fpclassify'], 'FP_SUBNORMAL')
        self.assertRaises(ValueError, m.fromBits, '102')

    def testRealFunctionsAgainstLibm(self):
        m = self.m
        args = [-7.5, -1.3, -.2, 0., .1, .7, 1., 2.5, 9.75]
        pairs = (('sin', math.sin), ('cos', math.cos), ('tan', math.tan), ('atan', math.atan), ('sinh', math.sinh),
                 ('cosh', math.cosh), ('tanh', math.tanh), ('asinh', math.asinh), ('exp', math.exp), ('erf', math.erf),
                 ('erfc', math.erfc), ('expm1', math.expm1), ('fabs', math.fabs), ('abs', abs), ('floor', math.floor),
                 ('ceil', math.ceil), ('trunc', math.trunc))
        for name, ref in pairs:
            for x in args:
                got = getattr(m, name)(x)
                self.assertIsInstance(got, float, name)
                self.assertTrue(math.isclose(got, ref(x), rel_tol=4e-16, abs_tol=1e-300), '%s(%r)=%r, libm %r' % (name, x, got, ref(x)))
        for x in [.1, .7, 1., 2.5, 9.75]:
            for name, ref in (('log', math.log), ('log10', math.log10), ('log2', math.log2), ('sqrt', math.sqrt),
                              ('log1p', math.log1p), ('tgamma', math.gamma), ('cbrt', lambda v: v ** (1 / 3.))):
                self.assertTrue(math.isclose(getattr(m, name)(x), ref(x), rel_tol=4e-16, abs_tol=1e-300), name)
        # lgamma from closed forms (glibc's is a few ulps off at 2.5): Γ(1/2) = √π, Γ(5/2) = 3√π/4, Γ(-1/2) = -2√π
        sp = math.sqrt(math.pi)
        for x, g in ((.5, sp), (2.5, .75 * sp), (-.5, -2 * sp)):
            self.assertTrue(math.isclose(m.lgamma(x), math.log(abs(g)), rel_tol=4e-16), x)
            self.assertTrue(math.isclose(m.tgamma(x), g, rel_tol=4e-16), x)
        for x, y in ((3., 4.), (-1., 2.), (2., -7.)):
            self.assertEqual(m.hypot(x, y), math.hypot(x, y))
            self.assertEqual(m.atan2(x, y), math.atan2(x, y))
            self.assertEqual(m.pow(abs(x), y), abs(x) ** y)

    def testFormulasAndCSemantics(self):
        m = self.m
        self.assertEqual(m.cbrt(-8), -2.)
        self.assertEqual(m.exp2(3), 8.)
        self.assertEqual(m.log2(8), 3.)
        self.assertEqual(m.tgamma(5), 24.)
        self.assertEqual(m.factorial(5), 120.)
        self.assertEqual(m.erf(.3) + m.erfc(.3), 1.)
        # outside the real domain: NaN, at a pole: inf; the Complex overloads
        for v in (m.sqrt(-1), m.acos(2), m.log(-1), m.tgamma(-1), m.asin(1.5)):
            self.assertTrue(math.isnan(v))
        self.assertEqual((m.log(0), m.lgamma(-1), m.atanh(1), m.pow(0, -1)), (-math.inf, math.inf, math.inf, math.inf))
        self.assertEqual(m.sqrt(-1 + 0j), 1j)
        self.assertAlmostEqual(m.exp(1j * math.pi), -1, delta=1e-15)
        self.assertEqual((m.real(3 + 4j), m.imag(3 + 4j), m.abs(3 + 4j), m.squaredNorm(3 + 4j), m.conj(3 + 4j)), (3., 4., 5., 25., 3 - 4j))
        self.assertAlmostEqual(m.arg(1j), math.pi / 2, delta=1e-16)
        self.assertAlmostEqual(abs(m.polar(2, math.pi / 2) - 2j), 0, delta=1e-15)
        # rounding: round halfway away from zero, rint to even; exact remainders
        self.assertEqual((m.round(2.5), m.round(-2.5), m.rint(2.5), m.rint(3.5), m.trunc(-2.7), m.floor(-.5), m.ceil(-.5)),
                         (3., -3., 2., 4., -2., -1., 0.))
        self.assertEqual((m.fmod(-7, 3), m.fmod(7, -3), m.remainder(7, 2), m.remainder(5, 2)), (-1., 1., -1., 1.))
        import ctypes  # remquo against the C library's
        libm = ctypes.CDLL('libm.so.6')
        libm.remquo.restype, libm.remquo.argtypes = ctypes.c_double, [ctypes.c_double, ctypes.c_double, ctypes.POINTER(ctypes.c_int)]
        for x, y in ((7, 2), (100, 3), (-7, 2), (-100, 3), (1e10, 3), (5.5, -1.25)):
            q = ctypes.c_int()
            r = libm.remquo(x, y, ctypes.byref(q))
            self.assertEqual(m.remquo(x, y), (r, q.value), (x, y))
            self.assertEqual((m.remainder(x, y), m.fmod(x, y)), (math.remainder(x, y), math.fmod(x, y)))
        self.assertEqual(m.fmod(1e300, 3.), math.fmod(1e300, 3.))
        self.assertEqual(m.fma(.1, 10, -1), float(fractions.Fraction(.1) * 10 - 1))  # rounded once: not 0.
        self.assertEqual((m.frexp(8), m.ldexp(.5, 4), m.modf(-2.5), m.ilogb(8), m.logb(.3), m.ilogb(0)), ((.5, 4), 8., (-.5, -2.), 3, -2., -2 ** 31))
        self.assertEqual((m.sgn(-3), m.sign(0), m.sgn(2.5), m.max(1, 2), m.min(1, 2), m.max(math.nan, 1)), (-1, 0, 1, 2., 1., 1.))
        self.assertEqual((m.isnan(math.nan), m.isinf(-math.inf), m.isfinite(1e308), m.isfinite(math.inf)), (True, True, True, False))
        # special functions: J_0(1), L_3^2(x) = (x^3 - 15 x^2 + 60 x - 60)/(-6)... from their closed forms
        self.assertAlmostEqual(m.cylBesselJ(0, 1), 0.7651976865579666, delta=1e-16)
        x = .5
        self.assertAlmostEqual(m.laguerre(3, 2, x), (-x ** 3 + 15 * x ** 2 - 60 * x + 60) / 6, delta=1e-14)
        th, ph = .3, .4
        y21 = -math.sqrt(15 / (8 * math.pi)) * math.sin(th) * math.cos(th) * complex(math.cos(ph), math.sin(ph))
        self.assertAlmostEqual(abs(m.sphericalHarmonic(2, 1, th, ph) - y21), 0, delta=1e-15)
        self.assertEqual(m.sphericalHarmonic(1, 2, th, ph), 0)  # |m| > l
        # Eigen's fuzzy comparisons
        self.assertTrue(m.isApprox(1, 1 + 1e-13, 1e-12))
        self.assertFalse(m.isApprox(1, 1 + 1e-11, 1e-12))
        self.assertTrue(m.isMuchSmallerThan(1e-13, 1, 1e-12))
        self.assertTrue(m.isApproxOrLessThan(1, 2, 1e-12))
        self.assertTrue(m.isEqualFuzzy(1, 1 + 1e-17))
        self.assertFalse(m.isEqualFuzzy(1, 1 + 1e-15))
        for _ in range(20):
            self.assertTrue(-1 < m.random() < 1)
            self.assertTrue(2 < m.random(2, 3) < 3)

    def testConstantsAndLimits(self):
        m = self.m
        self.assertEqual((m.Pi(), m.Log2(), m.HP1.Pi()), (math.pi, math.log(2), math.pi))
        self.assertAlmostEqual(m.Euler(), 0.5772156649015329, delta=1e-16)
        self.assertAlmostEqual(m.Catalan(), 0.915965594177219, delta=1e-15)
        self.assertEqual((m.epsilon(), m.highest(), m.lowest(), m.smallest_positive()),
                         (sys.float_info.epsilon, sys.float_info.max, -sys.float_info.max, sys.float_info.min))
        self.assertEqual(m.dummy_precision(), 1e-12)
        digits10 = wrapper._compiledVersions()['digits10']
        self.assertEqual((m.getDigits10(1), m.RealHPConfig.getDigits10(1), m.getDigits2(1)), (digits10, digits10, 53))
        self.assertEqual((m.getRealHPCppDigits10(), m.getRealHPPythonDigits10()), ((digits10,), (digits10,)))
        self.assertEqual((m.RealHPConfig.extraStringDigits10, m.RealHPConfig.isEnabledRealHP, m.RealHPConfig.getSupportedByMinieigen()), (4, False, (1,)))
        self.assertEqual((m.HP1.AddCost, m.HP1.ComplexMulCost, m.HP1.IsSigned, m.HP1.IsComplex), (1, 6, 1, 0))
        self.assertFalse(m.usesHP())
        self.assertFalse(m.needsMpmathAtN(1))
        self.assertRaises(ValueError, m.needsMpmathAtN, 0)
        self.assertRaises(ValueError, m.getDigits10, 2)

    def testConversionsAndDocumentedHelpers(self):
        m = self.m
        self.assertEqual((m.toHP1('-9.81'), m.toHP1(-9.81), m.Real('1.23'), m.Real1(2)), (-9.81, -9.81, 1.23, 2.))
        self.assertEqual((m.radiansHP1(180), m.radians(90), m.degrees(math.pi), m.degreesHP1(math.pi / 2)), (math.pi, math.pi / 2, 180., 90.))
        self.assertEqual((m.toInt(-2.7), m.toLong(3e10), m.toDouble(1.5), m.roundTrip(.1)), (-2, 30000000000, 1.5, .1))
        self.assertRaises(OverflowError, m.toInt, 3e10)
        self.assertEqual(list(m.linspace(0, 1, 5)), [0., .25, .5, .75, 1.])
        self.assertEqual((m.getDemangledName(), m.getDemangledNameComplex()), ('double', 'std::complex<double>'))
        v = m.Var()
        v.val, v.cpl = 3, 1 + 2j
        self.assertEqual((v.val, v.cpl), (3., 1 + 2j))
        self.assertIsInstance(v.val, float)
        self.assertRaises(TypeError, setattr, v, 'val', 'x')

    def testUlpsAndRawBits(self):
        m = self.m
        self.assertEqual(m.getFloatDistanceULP(1., math.nextafter(1., 2.)), 1.)
        self.assertEqual(m.getFloatDistanceULP(2., 1.), -2. ** 52)
        self.assertEqual(m.getFloatDistanceULP(0., 5e-324), 1.)
        self.assertEqual(m.getFloatDistanceULP(-1., 1.), 2 * 1023 * 2. ** 52)
        self.assertEqual(m.getRawBits(1.), '0011111111110000' + '0' * 48)
        # the encoder that long double and float128 builds use, checked on doubles against the processor's bits
        _m = sys.modules['yade._math']
        for x in (1., -2.5, 1e-310, 1.23, math.inf, math.nan):
            self.assertEqual(_m._encode(_m._ctx.mpf(x)), format(struct.unpack('<Q', struct.pack('<d', x))[0], 'b').rjust(64, '0'), x)
        self.assertEqual(m.isThisSystemLittleEndian(), sys.byteorder == 'little')

    def testBadInputNamesTheProblem(self):
        m = self.m
        with self.assertRaisesRegex(TypeError, 'sqrt.*decimal string.*toHP1'):
            m.sqrt('2')
        with self.assertRaisesRegex(TypeError, 'expected a number'):
            m.sin(None)
        with self.assertRaisesRegex(TypeError, 'must be real'):
            m.erf(1j)
        with self.assertRaisesRegex(ValueError, 'not a decimal number'):
            m.toHP1('abc')
        with self.assertRaisesRegex(AttributeError, 'RealHP<2> is not available'):
            m.HP2.sqrt(2)
        with self.assertRaisesRegex(NotImplementedError, 'getRealHPErrors'):
            m.getRealHPErrors([1, 2])
        with self.assertRaisesRegex(ValueError, 'non-negative'):
            m.factorial(-1)
        with self.assertRaisesRegex(TypeError, 'takes 2 arguments'):
            m.hypot(1)


class TestMathPrecisions(unittest.TestCase):
    """The same modules as a long double or a float128 build has them: mpmath numbers of that precision."""

    def testFloat128(self):
        _m, m = _loadMathAt('float128')
        self.addCleanup(setattr, mpmath.mp, 'prec', mpmath.mp.prec)
        mpmath.mp.prec = 113  # as importing yade._math sets it in such a build
        self.assertTrue(m.usesHP())
        self.assertEqual(_m._testPrecAfterImport, 113)  # Python's mpmath arithmetic keeps the digits of Real
        self.assertTrue(m.needsMpmathAtN(1))
        self.assertEqual((m.getDigits10(1), m.getDigits2(1)), (33, 113))
        self.assertEqual(m.epsilon(), mpmath.mpf(2) ** -112)
        two = m.sqrt(2)
        self.assertIsInstance(two, mpmath.mpf)
        ctx = mpmath.MPContext()
        ctx.prec = 113
        self.assertEqual(two, ctx.sqrt(2))
        self.assertNotEqual(float(two), two)  # more than the digits of double
        self.assertEqual(abs(two * two - 2) <= 2 * m.epsilon(), True)
        # decimal strings keep their digits; a float would have lost them (the documented RuntimeError)
        third = m.toHP1('0.333333333333333333333333333333333')
        self.assertLess(abs(third - ctx.mpf(1) / 3), ctx.mpf('1e-33'))
        with self.assertRaisesRegex(RuntimeError, 'decimal string'):
            m.toHP1(1.23)
        self.assertEqual(m.Real('1.5'), 1.5)
        self.assertEqual(m.sqrt('4'), 2)
        d = m.getDecomposedReal('1.23')
        self.assertEqual(len(d['bits']), 113)
        self.assertEqual(d['bits'][:52], _BITS_1_23[:52])  # the same number to the 52nd bit, then its own bits
        self.assertNotEqual(d['bits'][53:], '0' * 60)
        self.assertEqual(m.getDecomposedReal(1.23)['bits'], _BITS_1_23 + '0' * 60)  # binary fidelity of a double
        self.assertEqual(m.getRawBits(1), '0' + '0' + '1' * 14 + '0' * 112)
        self.assertEqual(m.getFloatDistanceULP(1, 1 + m.epsilon()), 1)
        self.assertEqual(m.radiansHP1(180), ctx.pi)
        self.assertEqual(m.highest(), ctx.ldexp(2 - ctx.ldexp(1, -112), 16383))
        self.assertEqual(len(m.linspace(0, 1, 3)), 3)

    def testLongDouble(self):
        _m, m = _loadMathAt('long double')
        self.assertEqual((m.getDigits10(1), m.getDigits2(1), m.epsilon()), (18, 64, mpmath.mpf(2) ** -63))
        # x87 extended in 16 bytes: padding, sign, 15 exponent bits, the explicit integer bit, 63 fraction bits
        self.assertEqual(m.getRawBits(1), '0' * 48 + '0' + '0' + '1' * 14 + '1' + '0' * 63)
        self.assertEqual(m.getRawBits(-2), '0' * 48 + '1' + '1' + '0' * 13 + '0' + '1' + '0' * 63)
        self.assertEqual(m.getRawBits(math.nan), '0' * 48 + '0' + '1' * 15 + '11' + '0' * 62)  # the quiet NaN
        self.assertEqual(m.getRawBits(math.inf), '0' * 48 + '0' + '1' * 15 + '1' + '0' * 63)
        with mpmath.workprec(64):
            self.assertEqual(m.dummy_precision(), mpmath.mpf('1e-15'))
        self.assertEqual(m.fmod(-7, 3), -1)


@contextlib.contextmanager
def _stderr():
    buf = io.StringIO()
    old, sys.stderr = sys.stderr, buf
    try:
        yield buf
    finally:
        sys.stderr = old


class TestLog(unittest.TestCase):
    def setUp(self):
        from yade import _log, log
        self.log, self._log = log, _log
        S = _log._State
        self.saved = (dict(S.levels), set(S.known), S.default, S.fileDefault, list(S.streams), dict(S.files), S.colors, set(S.once), yade.__dict__.get('logLevel'))
        S.levels, S.default, S.streams, S.files, S.once = {}, None, ['clog'], {}, set()

    def tearDown(self):
        S = self._log._State
        for f in S.files.values():
            f.close()
        S.levels, S.known, S.default, S.fileDefault, S.streams, S.files, S.colors, S.once, lvl = self.saved
        if lvl is None:
            yade.__dict__.pop('logLevel', None)
        else:
            yade.logLevel = lvl

    def testSetLevelChangesWhatAClassPrints(self):
        log = self.log
        self.assertEqual((log.TRACE, log.DEBUG, log.INFO, log.WARN, log.ERROR, log.FATAL, log.NOFILTER), (6, 5, 4, 3, 2, 1, 0))
        lg = log.logger('NewtonIntegrator')
        with _stderr() as err:
            lg.debug('hidden at the default WARN')
            log.setLevel('NewtonIntegrator', log.TRACE)
            lg.debug('shown at TRACE')
            lg.trace('also shown')
            log.setLevel('NewtonIntegrator', 2)
            lg.warn('hidden at ERROR')
            lg.error('shown at ERROR')
            log.unsetLevel('NewtonIntegrator')
            lg.warn('shown again: Default')
            lg.info('hidden: Default is WARN')
        lines = err.getvalue().splitlines()
        self.assertEqual([l.split(': ', 1)[1] for l in lines], ['shown at TRACE', 'also shown', 'shown at ERROR', 'shown again: Default'])
        # the documented format: <severity level> ClassName:LineNumber FunctionName: Log Message
        self.assertRegex(lines[0], r'^DEBUG NewtonIntegrator:\d+ testSetLevelChangesWhatAClassPrints: shown at TRACE$')
        self.assertEqual(log.getUsedLevels(), {'Default': 3})
        log.setLevel('NewtonIntegrator', log.TRACE)
        self.assertEqual(log.getUsedLevels(), {'Default': 3, 'NewtonIntegrator': 6})
        allLevels = log.getAllLevels()
        self.assertEqual((allLevels['Default'], allLevels['NewtonIntegrator'], allLevels['ForceResetter'], allLevels['utils.py']), (3, 6, -1, -1))

    def testDefaultLevel(self):
        log = self.log
        yade.logLevel = 2  # what yade -f2 sets
        self.assertEqual(log.getDefaultLogLevel(), 2)
        with _stderr() as err:
            log.testAllLevels()
        self.assertEqual([l.split()[0] for l in err.getvalue().splitlines()], ['ERROR', 'FATAL', 'NOFILTER:'])
        for set_ in (lambda: log.setLevel('Default', log.INFO), lambda: log.setDefaultLogLevel(4)):
            log.setDefaultLogLevel(1)
            set_()
            self.assertEqual(log.getDefaultLogLevel(), 4)
        with _stderr() as err:
            log.testAllLevels()
        self.assertEqual([l.split()[0] for l in err.getvalue().splitlines()], ['INFO', 'WARN', 'ERROR', 'FATAL', 'NOFILTER:'])
        log.setLevel('Default', log.NOFILTER)
        with _stderr() as err:
            log.testAllLevels()
        self.assertEqual(err.getvalue().splitlines(), ['NOFILTER: Test all message, level 0 (NOFILTER).'])
        log.unsetLevel('Default')  # documented: max level, everything printed
        self.assertEqual(log.getDefaultLogLevel(), log.getMaxLevel())
        with _stderr() as err:
            log.testAllLevels()
        self.assertEqual(len(err.getvalue().splitlines()), 7)

    def testPackageWarningsGoThroughTheLevels(self):
        log = self.log

        def warned():
            with warnings.catch_warnings():
                warnings.simplefilter('always')
                with _stderr() as err:
                    O.reset()
                    utils.sphere((0, 0, 0), 1, dynamic=False)  # a deprecation warning of utils.py
            return err.getvalue()
        out = warned()
        self.assertRegex(out, r'^WARN  utils.py:\d+ \w+: DeprecationWarning: dynamic=False is deprecated')
        log.setLevel('utils.py', log.ERROR)
        self.assertEqual(warned(), '')
        log.unsetLevel('utils.py')
        self.assertNotEqual(warned(), '')
        log.setLevel('Default', log.ERROR)
        self.assertEqual(warned(), '')
        # a warning of another module is Python's
        with warnings.catch_warnings(), _stderr() as err:
            warnings.simplefilter('always')
            warnings.warn('not from yade')
        self.assertIn('UserWarning: not from yade', err.getvalue())

    def testColorsOnATerminal(self):
        log = self.log

        class Terminal(io.StringIO):
            def isatty(self):
                return True
        out = Terminal()
        old, sys.stdout = sys.stdout, out
        try:
            log.setOutputStream('cout', True)
            log.logger('X').warn('coloured')
            log.setUseColors(False)
            log.logger('X').warn('plain')
        finally:
            sys.stdout = old
        lines = out.getvalue().splitlines()
        self.assertTrue(lines[0].startswith('\033[33mWARN  X:') and lines[0].endswith('coloured\033[0m'), lines[0])
        self.assertTrue(lines[1].startswith('WARN  X:') and lines[1].endswith(': plain'), lines[1])

    def testCommandLineLevel(self):
        import subprocess
        from yade.tests import yadeExecutable
        with tempfile.TemporaryDirectory() as d:
            script = os.path.join(d, 's.py')
            with open(script, 'w') as f:
                f.write('import warnings\nwarnings.simplefilter("always")\nfrom yade import utils\n'  # (yade.log not imported)
                        'utils.sphere((0, 0, 0), 1, dynamic=False)\nfrom yade import log\nprint("default level", log.getDefaultLogLevel())\n')
            for opt, shown in (('-f3', True), ('-f2', False)):
                r = subprocess.run([yadeExecutable(), opt, '-n', '-x', script], capture_output=True, text=True, timeout=60, cwd=d)
                self.assertIn('default level %s' % opt[2], r.stdout)
                self.assertEqual('WARN  utils.py' in r.stderr, shown, r.stderr)

    def testOnceAndTimed(self):
        log, _log = self.log, self._log
        log.setLevel('Default', log.TRACE)
        with _stderr() as err:
            log.testOnceLevels()
            log.testOnceLevels()
        self.assertEqual(len(err.getvalue().splitlines()), 7)
        clock = [0.]

        def sleep(dt):
            clock[0] += dt
        saved = _log._now, _log._sleep
        _log._now, _log._sleep = (lambda: clock[0]), sleep
        try:
            with _stderr() as err:
                log.testTimedLevels()
        finally:
            _log._now, _log._sleep = saved
        counts = {lvl: 0 for lvl in range(7)}
        for line in err.getvalue().splitlines():
            counts[int(line.split('level ')[1][0])] += 1
        # 2.1 s: levels 0..2 every 2 s (at 0 and 2), 3..4 every 1 s (0, 1, 2), 5..6 every 0.5 s (0, .5, 1, 1.5, 2)
        self.assertEqual(counts, {0: 2, 1: 2, 2: 2, 3: 3, 4: 3, 5: 5, 6: 5})
        self.assertAlmostEqual(clock[0], 2.1, delta=.02)

    def testStreamsAndConfigFiles(self):
        log = self.log
        with tempfile.TemporaryDirectory() as d:
            f1 = os.path.join(d, 'a.log')
            with _stderr() as err:
                log.setOutputStream(f1, True)
                log.logger('X').warn('to the file')
                log.setOutputStream('cerr', False)
                log.logger('X').warn('to both')
                log.resetOutputStream()
                log.logger('X').warn('to stderr only')
            self.assertEqual([l.split(': ', 1)[1] for l in err.getvalue().splitlines()], ['to both', 'to stderr only'])
            with open(f1) as f:
                self.assertEqual([l.split(': ', 1)[1] for l in f.read().splitlines()], ['to the file', 'to both'])
            cfg = os.path.join(d, 'log.conf')
            log.setLevel('NewtonIntegrator', 5)
            log.setLevel('Default', 2)
            log.saveConfigFile(cfg)
            log.unsetLevel('NewtonIntegrator')
            log.setLevel('Default', 4)
            log.readConfigFile(cfg)
            self.assertEqual(log.getUsedLevels(), {'Default': 2, 'NewtonIntegrator': 5})
            with open(cfg, 'a') as f:
                f.write('Broken seven\n')
            with self.assertRaisesRegex(ValueError, 'log.conf:%d' % (len(open(cfg).read().splitlines()))):
                log.readConfigFile(cfg)
            self.assertRaises(IOError, log.readConfigFile, os.path.join(d, 'none.conf'))
        self.assertTrue(log.defaultConfigFileName().endswith('logging.conf'))
        self.assertRaises(ValueError, log.setLevel, 'X', 7)
        self.assertRaises(TypeError, log.setLevel, 'X', 'TRACE')
        self.assertRaises(TypeError, log.setLevel, 3, 3)
        self.assertRaises(TypeError, log.setUseColors, 'yes')


class TestLibVersionsAndConfig(unittest.TestCase):
    def testVersionsAreThoseOfThisBuild(self):
        from yade import libVersions as lv
        cv = wrapper._compiledVersions()
        self.assertEqual(lv.getVersion('eigen'), tuple(int(n) for n in cv['eigen'].split('.')))
        self.assertEqual(lv.getVersion('boost'), tuple(int(n) for n in cv['boost'].split('.')))
        self.assertEqual(lv.getVersion('python'), tuple(sys.version_info[:3]))
        self.assertEqual(lv.getVersion('mpmath'), tuple(int(n) for n in mpmath.__version__.split('.')[:3]))
        import numpy
        self.assertEqual(lv.getVersion('numpy')[:2], tuple(int(n) for n in numpy.__version__.split('.')[:2]))
        cpp, cmake = lv.getAllVersionsCpp(), lv.getAllVersionsCmake()
        self.assertEqual(cpp['sqlite'], [tuple(int(n) for n in cv['sqlite'].split('.')), cv['sqlite']])
        self.assertEqual(cmake['boost'][1], '%d%03d%02d' % lv.getVersion('boost'))
        for absent in ('qt', 'cgal', 'vtk', 'mpfr'):
            self.assertEqual(cpp[absent], [])
            self.assertIsNone(lv.getVersion(absent))
        self.assertIsNone(lv.getVersion('noSuchLibrary'))
        self.assertRaises(TypeError, lv.getVersion, 3)
        import yade._libVersions
        self.assertEqual(yade._libVersions.getAllVersionsCpp(), cpp)

    def testPrintAllVersions(self):
        from yade import libVersions as lv
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            lv.printAllVersions()
        text = buf.getvalue()
        self.assertEqual(text, lv.getAllVersions())
        cv = wrapper._compiledVersions()
        self.assertIn('Yade precision :  %d bits, %d decimal places, without mpmath, PrecisionDouble' % (53, cv['digits10'])
                      if cv['real'] == 'double' else 'with mpmath', text)
        rows = {l.split('|')[1].strip(): [c.strip() for c in l.split('|')[2:4]] for l in text.splitlines() if l.startswith('| ')}
        self.assertEqual(rows['library'], ['cmake', 'C++'])
        self.assertEqual(rows['eigen'], [cv['eigen'], cv['eigen']])
        self.assertEqual(rows['sqlite'], ['', cv['sqlite']])
        self.assertEqual(rows['mpmath'], [mpmath.__version__, ''])
        self.assertNotIn('cgal', rows)
        self.assertIn('Architecture   :  %s' % os.uname().machine, text)
        self.assertIn('Little endian  :  %s' % (sys.byteorder == 'little'), text)
        with open('/etc/os-release') as f:
            pretty = [l.split('=', 1)[1].strip().strip('"') for l in f if l.startswith('PRETTY_NAME=')][0]
        self.assertEqual(lv.getLinuxVersion(), pretty)
        rst = lv.getAllVersions(rstFormat=True)
        self.assertRegex(rst, r'\n\+=+\+=+\+=+\+\n')

    def testConfigPrecision(self):
        cv = wrapper._compiledVersions()
        self.assertEqual(config.realType, wrapper._realType())
        self.assertEqual(config.highPrecisionDecimalPlaces, cv['digits10'])
        self.assertEqual(config.highPrecisionBits, {'double': 53, 'long double': 64, 'float128': 113}[config.realType])
        self.assertEqual(config.highPrecisionMpmath, config.realType != 'double')
        self.assertIn('openmp', config.features)


class TestLinterpolation(unittest.TestCase):
    def testDocumentedFunctions(self):
        from yade import linterpolation as li
        x, y = [0, 1, 3], [1, 1, 3]
        self.assertEqual(li.integral(x, y), 1 + 2 * (1 + 3) / 2.)
        # f(t)=t on [1,3]: (x^2-1)/2 = 2 -> x = sqrt(5)
        self.assertAlmostEqual(li.revIntegrateLinear(2, 1, 1, 3, 3), math.sqrt(5), delta=1e-15)
        self.assertAlmostEqual(li.revIntegrateLinear(1.5, 0, 2, 1, 2), .75, delta=1e-15)
        self.assertRaises(ValueError, li.revIntegrateLinear, 10, 1, 1, 3, 3)  # not reached
        self.assertRaises(ValueError, li.revIntegrateLinear, 0, 0, 1, 2, -1)  # reached at 0 and at 2
        self.assertAlmostEqual(li.xFractionalFromIntegral(3, x, y), math.sqrt(5), delta=1e-15)
        self.assertAlmostEqual(li.xFractionalFromIntegral(.5, x, y), .5, delta=1e-15)
        self.assertRaises(ValueError, li.xFractionalFromIntegral, 5.5, x, y)
        # wraps around at xn: 9 = one period (5) + 4, reached at sqrt(7)
        self.assertAlmostEqual(li.xFromIntegral(9, x, y), 3 + math.sqrt(7), delta=1e-14)
        self.assertEqual(li.sanitizeInterpolation(x, y, -1, 5), ([-1, 0, 1, 3, 5], [1, 1, 1, 3, 3]))
        self.assertEqual(li.sanitizeInterpolation(x, y, 0, 2), (x, y))
        self.assertRaises(ValueError, li.integral, [0, 1], [1])
        self.assertRaises(ValueError, li.integral, [1, 0], [1, 1])


class TestBodiesHandling(unittest.TestCase):
    def setUp(self):
        O.reset()
        self.ids = O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((3, 0, 1), .5, mask=2),
                                    utils.facet([(0, 0, 5), (1, 0, 5), (0, 2, 6)])])

    def tearDown(self):
        O.reset()

    def testSpheresPackDimensions(self):
        from yade import bodiesHandling as bh
        d = bh.spheresPackDimensions()
        self.assertEqual((d['min'], d['max'], d['number']), (Vector3(-1, -1, -1), Vector3(3.5, 1, 1.5), 2))
        self.assertEqual((d['minId'], d['maxId']), (Vector3(0, 0, 0), Vector3(1, 0, 1)))
        self.assertEqual((d['center'], d['extends']), (Vector3(1.25, 0, .25), Vector3(4.5, 2, 2.5)))
        self.assertAlmostEqual(d['volume'], 4 / 3. * math.pi * (1 + .5 ** 3), delta=1e-12)
        self.assertAlmostEqual(d['mass'], 1000 * 4 / 3. * math.pi * (1 + .5 ** 3), delta=1e-9)
        self.assertEqual(bh.spheresPackDimensions([1, 0])['minId'], Vector3(0, 0, 0))  # found after the first
        self.assertEqual(bh.spheresPackDimensions(mask=2)['number'], 1)
        self.assertEqual(bh.spheresPackDimensions([O.bodies[1], 0], mask=1)['number'], 1)
        self.assertRaises(ValueError, bh.spheresPackDimensions, [2])  # a facet only: nothing to measure
        self.assertRaisesRegex(IndexError, 'spheresPackDimensions.*99', bh.spheresPackDimensions, [99])

    def testFacetsDimensions(self):
        from yade import bodiesHandling as bh
        d = bh.facetsDimensions()
        self.assertEqual(d['number'], 1)
        for k, v in (('min', (0, 0, 5)), ('max', (1, 2, 6)), ('center', (.5, 1, 5.5)), ('extends', (1, 2, 1))):
            self.assertAlmostEqual((d[k] - Vector3(v)).norm(), 0, delta=1e-14, msg=k)
        self.assertEqual(d['minId'], Vector3(2, 2, 2))
        # the vertices are relative to the facet's position and orientation
        f = O.bodies[2]
        corners = [f.state.pos + v for v in f.shape.vertices]
        q = Quaternion((0, 0, 1), math.pi / 2)
        f.state.ori = q
        turned = [f.state.pos + q * (c - f.state.pos) for c in corners]
        d = bh.facetsDimensions([2])
        for k in range(3):
            self.assertAlmostEqual(d['min'][k], min(c[k] for c in turned), delta=1e-14)
            self.assertAlmostEqual(d['max'][k], max(c[k] for c in turned), delta=1e-14)

    def testSpheresModify(self):
        from yade import bodiesHandling as bh
        q = Quaternion((0, 0, 1), math.pi / 2)
        c = Vector3(1.25, 0, .25)
        p0, p1 = [Vector3(O.bodies[i].state.pos) for i in (0, 1)]
        m1 = O.bodies[1].state.mass
        copies = bh.spheresModify([0, 1], shift=(0, 0, 1), scale=2, orientation=q, copy=True)
        self.assertEqual(len(copies), 2)
        self.assertEqual(len(O.bodies), 5)
        self.assertEqual((O.bodies[0].state.pos, O.bodies[0].shape.radius), (p0, 1))  # the originals are untouched
        for b, p, r in zip(copies, (p0, p1), (1, .5)):
            self.assertAlmostEqual((b.state.pos - (q * ((p - c) * 2) + c + Vector3(0, 0, 1))).norm(), 0, delta=1e-14)
            self.assertEqual(b.shape.radius, 2 * r)
        self.assertAlmostEqual(copies[1].state.mass, 8 * m1, delta=1e-9)
        self.assertEqual(copies[1].mask, 2)
        self.assertIs(bh.spheresModify([1], shift=(1, 0, 0)), True)
        self.assertEqual(O.bodies[1].state.pos, p1 + Vector3(1, 0, 0))
        self.assertRaises(ValueError, bh.spheresModify, [0], scale=0)
        dup = bh.sphereDuplicate(0)
        self.assertEqual((dup.state.pos, dup.shape.radius, dup.material), (p0, 1, O.bodies[0].material))
        self.assertRaises(ValueError, bh.sphereDuplicate, 2)


class TestPost2d(unittest.TestCase):
    def setUp(self):
        O.reset()
        O.bodies.append([utils.sphere((0, 0, 0), 1), utils.sphere((3, 5, 1), .5), utils.sphere((9, 9, 9), 1, fixed=True)])
        O.bodies[1].state.vel = (1, 2, 3)

    def tearDown(self):
        O.reset()

    def testFlatteners(self):
        from yade import post2d
        f = post2d.AxisFlatten(useRef=False, axis=1)
        self.assertEqual(f(O.bodies[1]), (3, 1))
        self.assertEqual((f.planar(O.bodies[1], Vector3(1, 2, 3)), f.normal(O.bodies[1], Vector3(1, 2, 3))), ((1, 3), 2))
        O.bodies[1].state.pos = (7, 7, 7)
        self.assertEqual(post2d.AxisFlatten(useRef=True, axis=0)(O.bodies[1]), (5, 1))
        c = post2d.CylinderFlatten(False, axis=2)
        self.assertAlmostEqual(c(O.bodies[1])[0], 7 * math.sqrt(2), delta=1e-14)
        r, z = c.planar(O.bodies[1], Vector3(1, 2, 3))
        self.assertAlmostEqual(r, 3 / math.sqrt(2), delta=1e-14)
        self.assertEqual(z, 3)
        self.assertAlmostEqual(c.normal(O.bodies[1], Vector3(1, 2, 3)), 1 / math.sqrt(2), delta=1e-14)
        h = post2d.HelixFlatten(False, (0, 100), .5, axis=2, periodStart=1)
        (rr, dh), theta = h.project((0, 2, 1 + .5 * (math.pi / 2 + 2 * math.pi) + .1))
        self.assertAlmostEqual((rr, dh, theta)[1], .1, delta=1e-14)
        self.assertAlmostEqual(theta, math.pi / 2 + 2 * math.pi, delta=1e-14)
        self.assertIsNone(post2d.HelixFlatten(False, (0, 1), .5)(O.bodies[1]))
        self.assertRaises(ValueError, post2d.AxisFlatten, axis=3)

    def testRawData(self):
        from yade import post2d
        f = post2d.AxisFlatten(False, axis=2)
        d = post2d.data(lambda b: b.shape.radius * 10, f)
        self.assertEqual(d['type'], 'rawScalar')
        self.assertEqual((list(d['x']), list(d['y']), list(d['val']), list(d['radii'])), ([0, 3], [0, 5], [10, 5], [1, .5]))
        self.assertEqual(d['bbox'], ((0, 0), (3, 5)))
        self.assertEqual(len(post2d.data(lambda b: 1, f, onlyDynamic=False)['x']), 3)
        d = post2d.data(lambda b: b.state.vel, post2d.AxisFlatten(False, axis=1))  # a 3-vector: flattener.planar
        self.assertEqual((d['type'], list(d['valX']), list(d['valY'])), ('rawVector', [0, 1], [0, 3]))
        d = post2d.data(lambda b: None if b.id == 0 else 1., f)
        self.assertEqual(list(d['x']), [3])
        self.assertRaises(ValueError, post2d.data, lambda b: None, f)

    def testInteractions(self):
        from yade import post2d
        _twoSpheresInContact()
        O.step()
        fn = O.interactions[0, 1].phys.normalForce.norm()
        d = post2d.data(lambda i: i.phys.normalForce.norm(), post2d.AxisFlatten(False, 0), intr=True, radius=lambda i: .1)
        # at the contact point (0, 0, 0.95) projected along x; the radius from the callable
        self.assertEqual((list(d['x']), list(d['y']), list(d['val']), list(d['radii'])), ([0], [.95], [fn], [.1]))

    def testSmoothData(self):
        from yade import post2d
        f = post2d.AxisFlatten(False, axis=2)
        sd, t = .8, 2.9  # cut-off 2.32: cells (±2.125, ±1.1) from a point are in its box, not in its disc
        d = post2d.data(lambda b: b.shape.radius * 10, f, stDev=sd, relThreshold=t, div=(4, 5), margin=(1, 2))
        self.assertEqual(d['type'], 'smoothScalar')
        self.assertEqual(d['bbox'], ((-1, -2), (4, 7)))
        for got, want in ((d['x'], [-.375, .875, 2.125, 3.375]), (d['y'], [-1.1, .7, 2.5, 4.3, 6.1])):  # cell centers
            self.assertEqual(len(got), len(want))
            for g, w in zip(got, want):
                self.assertAlmostEqual(g, w, delta=1e-14)
        pts, vals = ((0, 0), (3, 5)), (10, 5)

        def weight(gx, gy, p, k=1.):
            r2 = (gx - p[0]) ** 2 + (gy - p[1]) ** 2
            return 0 if r2 > (t * sd) ** 2 else math.exp(-r2 / (2 * sd ** 2)) / (2 * math.pi * sd ** 2)
        dA = post2d.data(lambda b: b.shape.radius * 10, f, stDev=sd, relThreshold=t, div=(4, 5), margin=(1, 2), perArea=1)
        for j, gy in enumerate(d['y']):
            for i, gx in enumerate(d['x']):
                w = [weight(gx, gy, p) for p in pts]
                if sum(w) == 0:
                    self.assertTrue(math.isnan(d['val'][j][i]))
                else:
                    self.assertAlmostEqual(d['val'][j][i], sum(wi * v for wi, v in zip(w, vals)) / sum(w), delta=1e-12)
                self.assertAlmostEqual(dA['val'][j][i], sum(wi * v for wi, v in zip(w, vals)) / (1 - math.exp(-t * t / 2)), delta=1e-12)
        dC = post2d.data(lambda b: 1., f, stDev=1, div=(2, 1), perArea=2)
        # cells of 1.5 x 5: one body in each
        self.assertEqual([list(r) for r in dC['val']], [[1 / 7.5, 1 / 7.5]])
        dv = post2d.data(lambda b: b.state.vel, f, stDev=sd, div=(4, 5))
        self.assertEqual(dv['type'], 'smoothVector')
        self.assertEqual(dv['valX'].shape, (5, 4))

    def testPlotOnlyWhenAsked(self):
        from yade import post2d
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        from matplotlib.collections import PatchCollection
        from matplotlib.image import AxesImage
        from matplotlib.quiver import Quiver
        self.assertRaises(ValueError, post2d.plot, {'type': 'other'})
        f = post2d.AxisFlatten(False, axis=2)
        fig = plt.figure()
        try:
            ax = fig.gca()
            d = post2d.data(lambda b: b.shape.radius, f)
            a, mp = post2d.plot(d, axes=ax)  # circles of the particles' radii coloured by the value
            self.assertIs(a, ax)
            self.assertIsInstance(mp, PatchCollection)
            self.assertEqual(list(mp.get_array()), [1, .5])
            self.assertEqual(len(mp.get_paths()), 2)
            for kw in ({}, {'stDev': 3., 'div': (3, 4)}):  # vectors: arrows coloured by the magnitude
                d = post2d.data(lambda b: b.state.vel, f, **kw)
                a, mp = post2d.plot(d, axes=ax)
                self.assertIsInstance(mp, Quiver)
                self.assertTrue(numpy.array_equal(numpy.ma.filled(mp.U, numpy.nan).ravel(), numpy.ravel(d['valX']), equal_nan=True))
                self.assertTrue(numpy.array_equal(numpy.ma.filled(mp.get_array(), numpy.nan).ravel(),
                                                  numpy.hypot(d['valX'], d['valY']).ravel(), equal_nan=True))
            d = post2d.data(lambda b: b.shape.radius, f, stDev=1., div=(3, 4))
            a, mp = post2d.plot(d, axes=ax, cbar=True)  # an image of the grid
            self.assertIsInstance(mp, AxesImage)
            self.assertEqual(mp.get_array().shape, (4, 3))
            self.assertEqual(tuple(mp.get_extent()), (0., 3., 0., 5.))
        finally:
            plt.close(fig)


class TestTiming(unittest.TestCase):
    def tearDown(self):
        O.timingEnabled = False
        O.reset()

    def testRuntimeStatsReset(self):
        from yade import timing
        _twoSpheresInContact()
        O.engines[-1].label = 'newton'
        O.timingEnabled = True
        O.run(5, True)
        self.assertEqual(timing.runtime(), sum(e.execTime for e in O.engines))
        self.assertGreater(timing.runtime(), 0)
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            timing.stats()
        lines = buf.getvalue().splitlines()
        names = [l.split()[0] for l in lines[2:]]
        self.assertEqual(names, ['ForceResetter', 'InsertionSortCollider', 'Bo1_Sphere_Aabb', 'InteractionLoop', 'Ig2_Sphere_Sphere_ScGeom',
                                 'Ip2_FrictMat_FrictMat_FrictPhys', 'Law2_ScGeom_FrictPhys_CundallStrack', '"newton"', 'TOTAL'])
        self.assertEqual(lines[-1].split()[1], '%dus' % (timing.runtime() // 1000))
        timing.reset()
        self.assertEqual(timing.runtime(), 0)


if __name__ == '__main__':
    unittest.main()
