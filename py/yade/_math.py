"""The math functions of ``Real`` and ``Complex`` (the documentation's ``yade._math``), in the build's precision.

One code path serves every precision: each function is computed with mpmath in a private context whose precision
is the significand of ``Real`` (53 bits for double, 64 for long double, 113 for float128). With ``Real = double``
the results are returned as Python ``float``/``complex`` (exact: the context rounds to 53 bits); with a wider
``Real`` they are ``mpmath.mpf``/``mpmath.mpc`` holding the value exactly, and importing the module raises the
precision of ``mpmath.mp`` to that of ``Real`` (if lower), so no digit is lost on the Python side. Arguments of real
functions keep C++ semantics: a result outside the real domain is NaN (``sqrt(-1)``), a pole is ±inf.
Decimal strings are accepted as arguments only when ``Real`` is wider than double (as by the original).
mpmath has no negative zero, so results that C++ gives as -0.0 are +0.0 here. Only ``RealHP<1>`` exists (``RealHPConfig.isEnabledRealHP`` is False).
"""
import builtins
import fractions
import random as _random
import struct
import sys

import mpmath

from yade import config

__all__ = []  # filled by _export below

_BITS, _DIGITS10 = config.highPrecisionBits, config.highPrecisionDecimalPlaces
_MAXEXP, _MINEXP = config._maxExponent, config._minExponent
_HP = config.highPrecisionMpmath
_REAL = config.realType
_ctx = mpmath.MPContext()
_ctx.prec = _BITS
if _HP and mpmath.mp.prec < _BITS:  # Python's arithmetic on the results keeps the digits of Real
    mpmath.mp.prec = _BITS


def _export(f):
    __all__.append(f.__name__)
    return f


def _define(name, f, doc):
    """Make the generated function *f* the module's function *name*."""
    f.__name__ = f.__qualname__ = name
    f.__doc__ = doc
    globals()[name] = f
    __all__.append(name)


# ------------------------------------------------------------------ conversions in and out

def _isComplex(x):
    return isinstance(x, (complex, mpmath.mpc, _ctx.mpc))


def _num(x, name, strings=None):
    """Argument x of function *name* as a number of the context (mpf or mpc)."""
    if isinstance(x, str):
        if not (_HP if strings is None else strings):
            raise TypeError('yade.math.%s: a decimal string argument (%r) needs a Real wider than double '
                            '(this build: %s); use yade.math.toHP1(%r) or a float' % (name, x, _REAL, x))
        try:
            return _ctx.mpf(x.strip())
        except (ValueError, TypeError):
            raise ValueError('yade.math.%s: %r is not a decimal number' % (name, x))
    if _isComplex(x):
        return _ctx.mpc(x)
    if isinstance(x, (int, float, mpmath.mpf, _ctx.mpf, fractions.Fraction)) or hasattr(x, '__float__'):
        try:
            return _ctx.mpf(x)
        except (TypeError, ValueError):
            return _ctx.mpf(float(x))
    raise TypeError('yade.math.%s: expected a number, not %s' % (name, type(x).__name__))


def _real(x, name):
    v = _num(x, name)
    if isinstance(v, _ctx.mpc):
        raise TypeError('yade.math.%s: the argument must be real, not complex (%r)' % (name, x))
    return v


def _int(x, name):
    if isinstance(x, bool) or not isinstance(x, int):
        try:
            if int(x) == x:
                return int(x)
        except (TypeError, ValueError, OverflowError):
            pass
        raise TypeError('yade.math.%s: expected an int, not %r' % (name, x))
    return x


def _out(v):
    """A context number as the Python value of Real/Complex: float/complex for double, mpf/mpc otherwise."""
    if isinstance(v, _ctx.mpc):
        return complex(v) if not _HP else mpmath.mp.make_mpc((v.real._mpf_, v.imag._mpf_))
    v = _ctx.mpf(v)
    return float(v) if not _HP else mpmath.mp.make_mpf(v._mpf_)  # mpmath's own class, the value exactly


_NAN, _INF = _ctx.nan, _ctx.inf


def _realResult(v):
    """C++ semantics of a real function: a value outside the real domain is NaN."""
    return _NAN if isinstance(v, _ctx.mpc) else v


def _frac(v):
    """Exact rational value of a finite context number."""
    sgn, man, exp, _ = _ctx.mpf(v)._mpf_
    man = -man if sgn else man
    return fractions.Fraction(man * 2 ** exp) if exp >= 0 else fractions.Fraction(man, 2 ** -exp)


def _fromFrac(f):
    """A rational rounded once to Real."""
    f = fractions.Fraction(f)
    return _ctx.make_mpf(mpmath.libmp.from_rational(f.numerator, f.denominator, _BITS, 'n'))


def _finite(v):
    return not (_ctx.isnan(v) or _ctx.isinf(v))


# ------------------------------------------------------------------ functions of a real or a complex argument

def _realOrComplex(name, fn, doc, realFn=None):
    """A function with the two C++ overloads: Complex -> Complex and Real -> Real (NaN outside the domain)."""
    def f(x):
        v = _num(x, name)
        if isinstance(v, _ctx.mpc):
            return _out(_ctx.mpc(fn(v)))
        return _out(_realResult(realFn(v) if realFn else fn(v)))
    _define(name, f, '%s(x): %s of a Real argument (Real result, NaN outside its domain) or of a Complex one.' % (name, doc))


def _atanhReal(v):
    return _ctx.inf * _ctx.sign(v) if _ctx.fabs(v) == 1 else _ctx.atanh(v)


for _name, _fn, _doc, _rfn in (
        ('sin', _ctx.sin, 'the sine (radians)', None), ('cos', _ctx.cos, 'the cosine (radians)', None),
        ('tan', _ctx.tan, 'the tangent (radians)', None), ('asin', _ctx.asin, 'the arc sine', None),
        ('acos', _ctx.acos, 'the arc cosine', None), ('atan', _ctx.atan, 'the arc tangent', None),
        ('sinh', _ctx.sinh, 'the hyperbolic sine', None), ('cosh', _ctx.cosh, 'the hyperbolic cosine', None),
        ('tanh', _ctx.tanh, 'the hyperbolic tangent', None), ('asinh', _ctx.asinh, 'the arc-hyperbolic sine', None),
        ('acosh', _ctx.acosh, 'the arc-hyperbolic cosine', None),
        ('atanh', _ctx.atanh, 'the arc-hyperbolic tangent', _atanhReal),
        ('exp', _ctx.exp, 'the base e exponential', None),
        ('log', _ctx.log, 'the natural logarithm', lambda v: -_INF if v == 0 else _ctx.log(v)),
        ('log10', _ctx.log10, 'the base 10 logarithm', lambda v: -_INF if v == 0 else _ctx.log10(v)),
        ('sqrt', _ctx.sqrt, 'the square root', None)):
    _realOrComplex(_name, _fn, _doc, _rfn)


@_export
def abs(x):
    """abs(x): the Real absolute value of a Real or Complex argument."""
    return _out(_ctx.fabs(_num(x, 'abs')))


@_export
def pow(x, y):
    """pow(x, y): x raised to the power y (Real for Real arguments, NaN outside the real domain; Complex otherwise)."""
    a, b = _num(x, 'pow'), _num(y, 'pow')
    if isinstance(a, _ctx.mpc) or isinstance(b, _ctx.mpc):
        return _out(_ctx.mpc(_ctx.power(a, b)))
    if a == 0 and b < 0:
        return _out(_INF)
    return _out(_realResult(_ctx.power(a, b)))


# ------------------------------------------------------------------ functions of Complex arguments

def _complexArg(x, name):
    return _ctx.mpc(_num(x, name))


@_export
def arg(x):
    """arg(x): the phase angle of the Complex argument, in radians."""
    return _out(_ctx.arg(_complexArg(x, 'arg')))


@_export
def conj(x):
    """conj(x): the complex conjugate."""
    return _out(_ctx.conj(_complexArg(x, 'conj')))


@_export
def real(x):
    """real(x): the real part of a Complex argument."""
    return _out(_complexArg(x, 'real').real)


@_export
def imag(x):
    """imag(x): the imaginary part of a Complex argument."""
    return _out(_complexArg(x, 'imag').imag)


@_export
def squaredNorm(x):
    """squaredNorm(x): the norm (squared magnitude) of the Complex argument (std::norm)."""
    z = _complexArg(x, 'squaredNorm')
    return _out(z.real ** 2 + z.imag ** 2)


@_export
def proj(x):
    """proj(x): the projection of the Complex argument onto the Riemann sphere."""
    z = _complexArg(x, 'proj')
    if _ctx.isinf(z.real) or _ctx.isinf(z.imag):
        return _out(_ctx.mpc(_INF, _ctx.mpf(0) if not (z.imag < 0) else -_ctx.mpf(0)))
    return _out(z)


@_export
def polar(x, y):
    """polar(rho, theta): the Complex of length rho and angle theta (radians)."""
    rho, theta = _real(x, 'polar'), _real(y, 'polar')
    return _out(_ctx.mpc(rho * _ctx.cos(theta), rho * _ctx.sin(theta)))


# ------------------------------------------------------------------ functions of Real arguments

def _realFn(name, fn, doc, nargs=1):
    def f(*args):
        if len(args) != nargs:
            raise TypeError('yade.math.%s takes %d argument%s (%d given)' % (name, nargs, '' if nargs == 1 else 's', len(args)))
        return _out(_realResult(fn(*[_real(a, name) for a in args])))
    _define(name, f, '%s: %s' % (name, doc))


def _integral(v, how):
    """floor/ceil/trunc/round/rint of a context number, exactly (inf and NaN are returned as they are)."""
    if not _finite(v):
        return v
    fr = _frac(v)
    n = {'floor': fr.__floor__, 'ceil': fr.__ceil__, 'trunc': fr.__trunc__,
         'round': lambda: int(fr.__abs__() + fractions.Fraction(1, 2)) * (1 if fr >= 0 else -1),
         'rint': lambda: builtins.round(fr)}[how]()
    return _fromFrac(n)


def _lgamma(v):
    if _ctx.isinf(v):
        return _INF
    if v <= 0 and v == _integral(v, 'floor'):
        return _INF
    return _ctx.re(_ctx.loggamma(v))  # log|gamma(v)| (loggamma is complex for negative v), rounded once


def _tgamma(v):
    if v == 0:
        return _INF
    if v < 0 and (v == _integral(v, 'floor') or _ctx.isinf(v)):
        return _NAN
    if _ctx.isinf(v):
        return v
    return _ctx.gamma(v)


def _logb(v):
    if v == 0:
        return -_INF
    if not _finite(v):
        return _INF if _ctx.isinf(v) else v
    return _ctx.mpf(_ctx.frexp(v)[1] - 1)


def _fmod(x, y, ieee):
    if not _finite(x) or y == 0 or _ctx.isnan(y):
        return _NAN, 0
    if _ctx.isinf(y):
        return x, 0
    fx, fy = _frac(x), _frac(y)
    q = fx / fy
    n = builtins.round(q) if ieee else q.__trunc__()
    return _fromFrac(fx - n * fy), n


for _name, _fn, _doc, _n in (
        ('cbrt', lambda v: _ctx.sign(v) * _ctx.cbrt(_ctx.fabs(v)) if _finite(v) else v, 'the cubic root.', 1),
        ('ceil', lambda v: _integral(v, 'ceil'), 'the smallest integer value not less than x.', 1),
        ('floor', lambda v: _integral(v, 'floor'), 'the largest integer value not greater than x.', 1),
        ('trunc', lambda v: _integral(v, 'trunc'), 'the nearest integer not greater in magnitude than x.', 1),
        ('round', lambda v: _integral(v, 'round'), 'the nearest integer, halfway cases away from zero.', 1),
        ('rint', lambda v: _integral(v, 'rint'), 'the nearest integer in the current rounding mode (to nearest, ties to even).', 1),
        ('erf', _ctx.erf, 'the error function.', 1),
        ('erfc', _ctx.erfc, 'the complementary error function, 1-erf(x).', 1),
        ('exp2', lambda v: _ctx.power(2, v), 'the base 2 exponential.', 1),
        ('expm1', _ctx.expm1, 'exp(x)-1.', 1),
        ('fabs', _ctx.fabs, 'the absolute value.', 1),
        ('lgamma', _lgamma, 'the natural logarithm of the absolute value of the gamma function.', 1),
        ('tgamma', _tgamma, 'the gamma function.', 1),
        ('log1p', lambda v: -_INF if v == -1 else _ctx.log1p(v), 'the natural logarithm of 1+x.', 1),
        ('log2', lambda v: -_INF if v == 0 else _ctx.log(v, 2), 'the binary logarithm.', 1),
        ('logb', _logb, 'the unbiased radix-independent exponent of x, as a Real.', 1),
        ('atan2', _ctx.atan2, 'atan2(y, x): the arc tangent of y/x in the quadrant given by the signs of the arguments.', 2),
        ('hypot', _ctx.hypot, 'hypot(x, y): sqrt(x*x+y*y) without undue overflow or underflow.', 2),
        ('fmod', lambda x, y: _fmod(x, y, False)[0], 'fmod(x, y): the remainder of x/y (sign of x).', 2),
        ('remainder', lambda x, y: _fmod(x, y, True)[0], 'remainder(x, y): the IEEE remainder of x/y.', 2),
        ('max', lambda x, y: y if _ctx.isnan(x) else (x if _ctx.isnan(y) else (x if x >= y else y)), 'max(x, y): the larger argument.', 2),
        ('min', lambda x, y: y if _ctx.isnan(x) else (x if _ctx.isnan(y) else (x if x <= y else y)), 'min(x, y): the smaller argument.', 2),
        ('fma', lambda x, y, z: _fromFrac(_frac(x) * _frac(y) + _frac(z)) if all(_finite(a) for a in (x, y, z)) else x * y + z,
         'fma(x, y, z): (x*y)+z rounded once.', 3)):
    _realFn(_name, _fn, _doc, _n)


@_export
def remquo(x, y):
    """remquo(x, y): (remainder(x, y), the sign and the last 3 bits of the quotient x/y rounded to nearest, as glibc)."""
    r, n = _fmod(_real(x, 'remquo'), _real(y, 'remquo'), True)
    return (_out(r), (-1 if n < 0 else 1) * (n.__abs__() % 8))


@_export
def frexp(x):
    """frexp(x): (fraction, exponent) with x = fraction*2**exponent and 0.5 <= |fraction| < 1 (0 for x=0)."""
    v = _real(x, 'frexp')
    if not _finite(v) or v == 0:
        return (_out(v), 0)
    m, e = _ctx.frexp(v)
    return (_out(m), int(e))


@_export
def ldexp(x, y):
    """ldexp(x, exp): x multiplied by 2 raised to the power exp."""
    return _out(_ctx.ldexp(_real(x, 'ldexp'), _int(y, 'ldexp')))


@_export
def modf(x):
    """modf(x): (fractional part, integral part), each with the sign of x (the order of std::modf's results)."""
    v = _real(x, 'modf')
    if _ctx.isinf(v):
        return (_out(_ctx.mpf(0) * _ctx.sign(v)), _out(v))
    i = _integral(v, 'trunc')
    return (_out(v - i), _out(i))


@_export
def ilogb(x):
    """ilogb(x): the unbiased exponent of x as an int (FP_ILOGB0 = -2147483648 for 0 and NaN, INT_MAX for inf)."""
    v = _real(x, 'ilogb')
    if v == 0 or _ctx.isnan(v):
        return -2 ** 31
    if _ctx.isinf(v):
        return 2 ** 31 - 1
    return int(_logb(v))


@_export
def sgn(x):
    """sgn(x): the sign of the argument, -1, 0 or 1."""
    v = _real(x, 'sgn')
    return 0 if (v == 0 or _ctx.isnan(v)) else (1 if v > 0 else -1)


@_export
def sign(x):
    """sign(x): the sign of the argument, -1, 0 or 1."""
    return sgn(x)


@_export
def isfinite(x):
    """isfinite(x): True when x is neither inf nor NaN."""
    return bool(_finite(_real(x, 'isfinite')))


@_export
def isinf(x):
    """isinf(x): True when x is ±inf."""
    return bool(_ctx.isinf(_real(x, 'isinf')))


@_export
def isnan(x):
    """isnan(x): True when x is NaN."""
    return bool(_ctx.isnan(_real(x, 'isnan')))


@_export
def factorial(x):
    """factorial(x): x! of the non-negative int x, as a Real."""
    n = _int(x, 'factorial')
    if n < 0:
        raise ValueError('yade.math.factorial: the argument must be non-negative, not %d' % n)
    return _out(_fromFrac(fractions.Fraction(mpmath.libmp.ifac(n))))


@_export
def cylBesselJ(k, x):
    """cylBesselJ(k, x): the Bessel function of the first kind J_k(x)."""
    return _out(_realResult(_ctx.besselj(_int(k, 'cylBesselJ'), _real(x, 'cylBesselJ'))))


@_export
def laguerre(n, m, x):
    """laguerre(n, m, x): the associated Laguerre polynomial L_n^m(x)."""
    n, m = _int(n, 'laguerre'), _int(m, 'laguerre')
    if n < 0 or m < 0:
        raise ValueError('yade.math.laguerre: the orders must be non-negative, not n=%d, m=%d' % (n, m))
    return _out(_ctx.laguerre(n, m, _real(x, 'laguerre')))


@_export
def sphericalHarmonic(l, m, theta, phi):
    """sphericalHarmonic(l, m, theta, phi): the spherical harmonic Y_l^m(theta, phi) (theta polar, phi azimuthal angle)."""
    l, m = _int(l, 'sphericalHarmonic'), _int(m, 'sphericalHarmonic')
    if l < 0:
        raise ValueError('yade.math.sphericalHarmonic: l must be non-negative, not %d' % l)
    return _out(_ctx.mpc(_ctx.spherharm(l, m, _real(theta, 'sphericalHarmonic'), _real(phi, 'sphericalHarmonic'))))


# ------------------------------------------------------------------ Eigen's fuzzy comparisons, conversions

@_export
def isApprox(a, b, eps):
    """isApprox(a, b, eps): True if |a-b| <= eps*min(|a|,|b|) (Eigen's definition)."""
    a, b, e = _real(a, 'isApprox'), _real(b, 'isApprox'), _real(eps, 'isApprox')
    return bool(_ctx.fabs(a - b) <= e * builtins.min(_ctx.fabs(a), _ctx.fabs(b)))


@_export
def isApproxOrLessThan(a, b, eps):
    """isApproxOrLessThan(a, b, eps): True if a <= b or isApprox(a, b, eps)."""
    return bool(_real(a, 'isApproxOrLessThan') <= _real(b, 'isApproxOrLessThan') or isApprox(a, b, eps))


@_export
def isMuchSmallerThan(a, b, eps):
    """isMuchSmallerThan(a, b, eps): True if |a| <= |b|*eps (Eigen's definition)."""
    return bool(_ctx.fabs(_real(a, 'isMuchSmallerThan')) <= _ctx.fabs(_real(b, 'isMuchSmallerThan')) * _real(eps, 'isMuchSmallerThan'))


@_export
def isEqualFuzzy(a, b):
    """isEqualFuzzy(a, b): True if |a-b| is smaller than epsilon()."""
    return bool(_ctx.fabs(_real(a, 'isEqualFuzzy') - _real(b, 'isEqualFuzzy')) < _EPS)


@_export
def roundTrip(x):
    """roundTrip(x): the argument x, converted to Real (its full precision)."""
    return _out(_real(x, 'roundTrip'))


@_export
def toHP1(x):
    """toHP1(x): RealHP<1> (= Real) converted from the argument (a number or a decimal string)."""
    return _out(_real(x, 'toHP1') if not isinstance(x, str) else _num(x, 'toHP1', strings=True))


@_export
def toDouble(x):
    """toDouble(x): Real converted to double, as a Python float."""
    return float(_real(x, 'toDouble'))


@_export
def toLongDouble(x):
    """toLongDouble(x): Real converted to long double, as a Python float."""
    return float(_real(x, 'toLongDouble'))


def _toInteger(x, name, bits):
    v = _real(x, name)
    if not _finite(v) or v.__abs__() >= 2 ** (bits - 1):
        raise OverflowError('yade.math.%s: %s does not fit a %d-bit integer' % (name, _ctx.nstr(v, _DIGITS10), bits))
    return int(_integral(v, 'trunc'))


@_export
def toInt(x):
    """toInt(x): Real converted (truncated) to int, as a Python int."""
    return _toInteger(x, 'toInt', 32)


@_export
def toLong(x):
    """toLong(x): Real converted (truncated) to long int, as a Python int."""
    return _toInteger(x, 'toLong', 64)


# ------------------------------------------------------------------ numeric limits and constants

_EPS = _ctx.ldexp(1, 1 - _BITS)


def _precision(p, name):
    p = _int(p, name)
    if p < 1:
        raise ValueError('yade.math.%s: Precision must be a positive number of bits, not %d' % (name, p))
    return p


def _constant(name, value, doc):
    def f(Precision=_BITS):
        _precision(Precision, name)  # the precision of Real is fixed in this build: accepted for compatibility
        return _out(+value)
    _define(name, f, '%s([Precision=%d]): %s, in Real.' % (name, _BITS, doc))


for _name, _value, _doc in (('Pi', _ctx.pi, 'the constant pi'), ('Euler', _ctx.euler, 'the Euler-Mascheroni constant'),
                            ('Catalan', _ctx.catalan, 'the Catalan constant'), ('Log2', _ctx.ln2, 'the natural logarithm of 2')):
    _constant(_name, _value, _doc)

_HIGHEST = _ctx.ldexp(_ctx.mpf(2) - _EPS, _MAXEXP - 1)


@_export
def epsilon(Precision=_BITS):
    """epsilon([Precision]) or epsilon(x): the difference between 1.0 and the next representable value of Real."""
    if not isinstance(Precision, int) or isinstance(Precision, bool):
        _real(Precision, 'epsilon')  # the epsilon(x) overload: any Real argument
    else:
        _precision(Precision, 'epsilon')
    return _out(_EPS)


@_export
def highest(Precision=_BITS):
    """highest([Precision]): the largest finite value of Real (std::numeric_limits<Real>::max())."""
    _precision(Precision, 'highest')
    return _out(_HIGHEST)


@_export
def lowest(Precision=_BITS):
    """lowest([Precision]): the lowest (negative) finite value of Real (std::numeric_limits<Real>::lowest())."""
    _precision(Precision, 'lowest')
    return _out(-_HIGHEST)


@_export
def smallest_positive():
    """smallest_positive(): the smallest normalised number greater than zero (std::numeric_limits<Real>::min())."""
    return _out(_ctx.ldexp(1, _MINEXP - 1))


@_export
def dummy_precision():
    """dummy_precision(): Eigen's NumTraits<Real>::dummy_precision(), the tolerance of its fuzzy comparisons
    (1e-12 for double, 1e-15 for long double, 10**-floor(0.9*digits10) otherwise)."""
    return _out(_ctx.mpf({'double': '1e-12', 'long double': '1e-15'}.get(_REAL, '1e-%d' % int(0.9 * _DIGITS10))))


@_export
def random(*args):
    """random() -> a symmetric random number in (-1,1); random(a, b) -> a random number in (a,b). Used by Eigen."""
    if len(args) not in (0, 2):
        raise TypeError('yade.math.random takes no argument or two (a, b), not %d' % len(args))
    a, b = (_real(args[0], 'random'), _real(args[1], 'random')) if args else (_ctx.mpf(-1), _ctx.mpf(1))
    return _out(a + (b - a) * _fromFrac(fractions.Fraction(_random.getrandbits(_BITS), 2 ** _BITS)))


# ------------------------------------------------------------------ the representation of Real (debugging)

_CLASSES = ('FP_NAN', 'FP_INFINITE', 'FP_ZERO', 'FP_SUBNORMAL', 'FP_NORMAL')


def _decompose(v):
    """(sign, exp, bits) with |v| = 0.bits * 2**exp, bits the Real's _BITS significand bits."""
    s = -1 if v < 0 else 1
    if v == 0:
        return s, 0, '0' * _BITS
    m, e = _ctx.frexp(_ctx.fabs(v))
    return s, int(e), format(int(_ctx.ldexp(m, _BITS)), 'b').rjust(_BITS, '0')


@_export
def fromBits(bits, exp=0, sign=1):
    """fromBits(bits[, exp=0[, sign=1]]): the Real sign * 0.bits * 2**exp, from a string of '0' and '1' (the
    representation of getDecomposedReal: fromBits(d['bits'], d['exp'], d['sign']) gives back the number)."""
    if not isinstance(bits, str) or not bits or set(bits) - {'0', '1'}:
        raise ValueError("yade.math.fromBits: bits must be a non-empty string of '0' and '1' characters, not %r" % (bits,))
    e = _int(exp, 'fromBits') - len(bits)
    return _out(_real(sign, 'fromBits') * _fromFrac(fractions.Fraction(int(bits, 2)) * fractions.Fraction(2) ** e))


@_export
def getDecomposedReal(x):
    """getDecomposedReal(x): a dict describing x: 'sign' (±1), 'exp', 'bits' (the significand bits, the most
    significant first; x = sign * 0.bits * 2**exp), 'fpclassify' (FP_NORMAL, FP_ZERO, ...), 'digits2' and 'ok'
    (whether fromBits gives x back)."""
    v = _real(x, 'getDecomposedReal')
    cls = 'FP_NAN' if _ctx.isnan(v) else 'FP_INFINITE' if _ctx.isinf(v) else 'FP_ZERO' if v == 0 else \
        'FP_SUBNORMAL' if _ctx.fabs(v) < _ctx.ldexp(1, _MINEXP - 1) else 'FP_NORMAL'
    d = {'fpclassify': cls, 'digits2': _BITS}
    if cls in ('FP_NAN', 'FP_INFINITE'):
        d.update(sign=(-1 if v < 0 else 1), exp=0, bits='', ok=True)
        return d
    s, e, bits = _decompose(v)
    d.update(sign=s, exp=e, bits=bits, ok=bool(fromBits(bits, e, s) == _out(v)))
    return d


def _encode(v):
    """The IEEE bits of v in the format of Real (x87 extended in 16 bytes for long double), the most significant
    first."""
    expBits, frac, explicit, total = {'double': (11, 52, False, 64), 'long double': (15, 63, True, 128),
                                      'float128': (15, 112, False, 128)}[_REAL]
    bias = 2 ** (expBits - 1) - 1
    s = 1 if v < 0 else 0
    if _ctx.isnan(v):
        e, m = 2 ** expBits - 1, (3 if explicit else 1) << (frac - 1)
    elif _ctx.isinf(v):
        e, m = 2 ** expBits - 1, (1 << frac) if explicit else 0
    elif v == 0:
        e, m = 0, 0
    else:
        _, ex, bits = _decompose(v)
        e = ex - 1 + bias
        sig = int(bits, 2)  # _BITS bits, the leading one included
        if e <= 0:  # subnormal
            sig, e = sig >> (1 - e), 0
        m = sig if explicit else sig & ((1 << frac) - 1)
    word = (s << (expBits + frac + (1 if explicit else 0))) | (e << (frac + (1 if explicit else 0))) | m
    return format(word, 'b').rjust(total, '0')


@_export
def getRawBits(x):
    """getRawBits(x): the bits of Real x in memory, the most significant first (sign, exponent, significand)."""
    v = _real(x, 'getRawBits')
    if _REAL == 'double':  # a float's own bits (mpmath would lose the sign of a zero or a NaN)
        return format(struct.unpack('<Q', struct.pack('<d', x if isinstance(x, float) else float(v)))[0], 'b').rjust(64, '0')
    return _encode(v)


@_export
def getFloatDistanceULP(arg1, arg2):
    """getFloatDistanceULP(a, b): the directed distance from a to b in units in the last place (the number of
    representable Reals between them, negative when b < a), as a Real."""
    a, b = _real(arg1, 'getFloatDistanceULP'), _real(arg2, 'getFloatDistanceULP')
    if not (_finite(a) and _finite(b)):
        raise ValueError('yade.math.getFloatDistanceULP: the arguments must be finite, not %s and %s' % (a, b))

    def ordinal(v):  # the index of v among the representable values (subnormals included)
        f = _frac(_ctx.fabs(v))
        if f < fractions.Fraction(2) ** (_MINEXP - 1):
            n = f / fractions.Fraction(2) ** (_MINEXP - _BITS)
        else:
            m, e = _ctx.frexp(_ctx.fabs(v))
            n = (int(e) - _MINEXP) * 2 ** (_BITS - 1) + _frac(m) * 2 ** _BITS
        return n if v >= 0 else -n
    return _out(_fromFrac(ordinal(b) - ordinal(a)))


@_export
def isThisSystemLittleEndian():
    """isThisSystemLittleEndian(): True if this system uses little endian architecture."""
    return sys.byteorder == 'little'


@_export
def getDemangledName():
    """getDemangledName(): the C++ type name of RealHP<1>."""
    return {'double': 'double', 'long double': 'long double', 'float128': 'boost::multiprecision::float128'}[_REAL]


@_export
def getDemangledNameComplex():
    """getDemangledNameComplex(): the C++ type name of ComplexHP<1>."""
    return {'double': 'std::complex<double>', 'long double': 'std::complex<long double>',
            'float128': 'boost::multiprecision::complex128'}[_REAL]


def _cppOnly(name, what):
    def f(*args, **kw):
        raise NotImplementedError('yade.math.%s: %s; this build has no C++ math module (yade.math computes with mpmath '
                                  'in the precision of Real)' % (name, what))
    _define(name, f, '%s: not available in this build (%s).' % (name, what))


for _name, _what in (('getEigenFlags', "it lists the Eigen flags of the C++ types"),
                     ('getEigenStorageOrders', "it lists the Eigen storage orders of the C++ types"),
                     ('getRealHPErrors', "it tests the C++ math functions against a higher RealHP<N>, and only RealHP<1> exists"),
                     ('testArray', "it tests the C++ std::array converters"),
                     ('testConstants', "it tests the C++ constants of RealHP<N>"),
                     ('testLoopRealHP', "it tests the C++ loop over the RealHP<N> types")):
    _cppOnly(_name, _what)


class RealHPConfig:
    """RealHPConfig provides information about the RealHP<N> types (only RealHP<1> = Real here)."""
    extraStringDigits10 = 4
    """How many extra digits to use when converting to decimal strings (does not affect double)."""
    isFloat128Broken = False
    isFloat128Present = _REAL == 'float128'
    isEnabledRealHP = False
    """RealHP<N> is available only for N = 1."""
    workaroundSlowBoostBinFloat = 1

    @staticmethod
    def _check(N):
        N = _int(N, 'RealHPConfig')
        if N < 1:
            raise ValueError('yade.math.RealHPConfig: N of RealHP<N> must be >= 1, not %d' % N)
        if N != 1:
            raise ValueError('yade.math.RealHPConfig: RealHP<%d> is not available in this build (only RealHP<1>: '
                             'RealHPConfig.isEnabledRealHP is False)' % N)
        return N

    @staticmethod
    def getDigits10(N):
        """getDigits10(N): std::numeric_limits<RealHP<N>>::digits10."""
        RealHPConfig._check(N)
        return _DIGITS10

    @staticmethod
    def getDigits2(N):
        """getDigits2(N): std::numeric_limits<RealHP<N>>::digits, the number of significand bits."""
        RealHPConfig._check(N)
        return _BITS

    @staticmethod
    def getSupportedByEigenCgal():
        """getSupportedByEigenCgal(): the N of the RealHP<N> supported by Eigen and CGAL."""
        return (1,)

    @staticmethod
    def getSupportedByMinieigen():
        """getSupportedByMinieigen(): the N of the RealHP<N> supported by minieigenHP."""
        return (1,)


__all__.append('RealHPConfig')


class Var:
    """The Var class is used to test to/from python converters for arbitrary precision Real: *val* holds one Real,
    *cpl* one Complex (both converted on assignment)."""
    __slots__ = ('_val', '_cpl')

    def __init__(self):
        self._val, self._cpl = _out(_ctx.mpf(0)), _out(_ctx.mpc(0))

    @property
    def val(self):
        """one Real variable for testing."""
        return self._val

    @val.setter
    def val(self, v):
        self._val = _out(_real(v, 'Var.val'))

    @property
    def cpl(self):
        """one Complex variable to test reading from and writing to it."""
        return self._cpl

    @cpl.setter
    def cpl(self, v):
        self._cpl = _out(_ctx.mpc(_num(v, 'Var.cpl')))


__all__.append('Var')


class HP1:
    """The functions of RealHP<1> (= Real) and Eigen's numerical traits of the type (yade.math.HP1.sqrt(2), ...)."""
    AddCost, MulCost, ReadCost = 1, 1, 1
    ComplexAddCost, ComplexMulCost, ComplexReadCost = 2, 6, 2
    IsComplex, IsInteger, IsSigned, RequireInitialization = 0, 0, 1, 0


for _name in list(__all__):
    if _name not in ('RealHPConfig', 'HP1'):
        setattr(HP1, _name, staticmethod(globals()[_name]))
HP1.RealHPConfig = RealHPConfig
__all__.append('HP1')
del _name
