"""Math functions of ``Real`` and ``Complex`` in the build's precision (the documentation's ``yade.math``).

All functions of :mod:`yade._math` (``sqrt``, ``erf``, ``getDecomposedReal``, ``RealHPConfig``, ...) are here, with
the Python helpers that keep scripts working in high precision: ``Real``/``toHP1`` (accepting decimal strings),
``radiansHP1``, ``linspace`` and the precision queries. With ``Real = double`` every result is a Python ``float``;
with a wider ``Real`` an mpmath number of that precision. ``yade.math.HP1`` holds the same functions; higher
``HPn`` do not exist in this build (``RealHPConfig.isEnabledRealHP`` is False).
"""
from yade._math import *  # noqa: F401,F403
from yade import _math
from yade._math import RealHPConfig, HP1, toHP1 as _toHP1

__all__ = list(_math.__all__) + ['Real', 'Real1', 'toHP1', 'degrees', 'degreesHP1', 'radians', 'radiansHP1', 'linspace',
                                 'needsMpmathAtN', 'usesHP', 'getRealHPCppDigits10', 'getRealHPPythonDigits10',
                                 'getDigits10', 'getDigits2']


def toHP1(arg):
    """Real (RealHP<1>) from *arg*, for calls like ``g = yade.math.toHP1("-9.81")`` that keep every digit of a
    decimal string when Real is wider than double. When Real is wider than double a Python float argument would
    already have lost the digits past the 15th, so it raises RuntimeError (use a string); with Real = double any
    number or decimal string is accepted."""
    if usesHP() and isinstance(arg, float):
        raise RuntimeError('yade.math.toHP1(%r): a Python float has only 15 significant digits, fewer than Real (%s, %d '
                           'digits); pass the number as a decimal string, e.g. toHP1("%r")' % (arg, _math._REAL, _math._DIGITS10, arg))
    return _toHP1(arg)


def Real(arg):
    """Real from *arg* (a number or a decimal string); the diagonal of the toHPn conversions, ``Real("1.23")`` gives
    the best Real approximation of the decimal 1.23."""
    return _toHP1(arg)


Real1 = Real
Real1.__doc__ = Real.__doc__


def _scaledByPi(arg, name, toDegrees):
    """arg·180/π or arg·π/180, rounded once to Real."""
    x, ctx = _math._real(arg, name), _math._ctx
    with ctx.extraprec(2 * ctx.prec):
        v = x * 180 / ctx.pi if toDegrees else x * ctx.pi / 180
    return _math._out(v)


def degrees(arg):
    """*arg* in radians converted to degrees, using yade.math.Real precision."""
    return _scaledByPi(arg, 'degrees', True)


degreesHP1 = degrees


def radians(arg):
    """*arg* in degrees converted to radians with the full precision of Real (Python's math.radians works in
    double only)."""
    return _scaledByPi(arg, 'radians', False)


radiansHP1 = radians


def linspace(a, b, num):
    """*num* numbers evenly spaced from *a* to *b* (both included): numpy.linspace when Real is double,
    mpmath.linspace in the precision of Real otherwise (numpy.linspace does not work with mpmath)."""
    if isinstance(num, bool) or not isinstance(num, int) or num < 0:
        raise ValueError('yade.math.linspace: num must be a non-negative int, not %r' % (num,))
    if not usesHP():
        import numpy
        return numpy.linspace(a, b, num)
    if num == 0:
        return []
    return _math._ctx.linspace(_math._real(a, 'linspace'), _math._real(b, 'linspace'), num)


def usesHP():
    """True if yade uses a Real with more than the 15 digits (53 bits) of double."""
    return _math._HP


def needsMpmathAtN(N):
    """True if RealHP<N> has more digits than double, so that mpmath is necessary in Python not to lose precision.
    *N* >= 1; only N = 1 exists in this build."""
    return RealHPConfig.getDigits2(N) > 53


def getRealHPCppDigits10():
    """The decimal digits of the RealHP<N> supported on the C++ side (Eigen, CGAL), one per N."""
    return tuple(RealHPConfig.getDigits10(N) for N in RealHPConfig.getSupportedByEigenCgal())


def getRealHPPythonDigits10():
    """The decimal digits of the RealHP<N> supported on the Python side (yade.minieigenHP), one per N."""
    return tuple(RealHPConfig.getDigits10(N) for N in RealHPConfig.getSupportedByMinieigen())


getDigits10 = RealHPConfig.getDigits10
getDigits2 = RealHPConfig.getDigits2
HP1.toHP1 = staticmethod(toHP1)
HP1.Real, HP1.Real1 = staticmethod(Real), staticmethod(Real)


def __getattr__(name):
    if len(name) > 2 and name.startswith('HP') and name[2:].isdigit():
        raise AttributeError('yade.math.%s: RealHP<%s> is not available in this build; only yade.math.HP1 exists '
                             '(RealHPConfig.isEnabledRealHP is False)' % (name, name[2:]))
    if len(name) > 4 and name.startswith('Real') and name[4:].isdigit():
        raise AttributeError('yade.math.%s: RealHP<%s> is not available in this build; use yade.math.Real'
                             % (name, name[4:]))
    raise AttributeError("module 'yade.math' has no attribute %r" % name)
