"""Module for rudimentary support of manipulation with piecewise-linear functions (the documentation's
``yade.linterpolation``).

Interpolation is always given as two lists of the same length, where the x-list must be increasing. Periodicity is
supported by supposing that the interpolation can wrap from the last x-value to the first x-value (which should be 0
for meaningful results). Non-periodic interpolation can be converted to periodic one by padding the interpolation
with constant head and tail using the sanitizeInterpolation function.
"""
import math

__all__ = ['integral', 'revIntegrateLinear', 'sanitizeInterpolation', 'xFractionalFromIntegral', 'xFromIntegral']


def _check(x, y, what):
    x, y = list(x), list(y)
    if len(x) != len(y):
        raise ValueError('yade.linterpolation.%s: x and y must have the same length (%d and %d)' % (what, len(x), len(y)))
    if not x:
        raise ValueError('yade.linterpolation.%s: the interpolation has no points' % what)
    if any(b < a for a, b in zip(x, x[1:])):
        raise ValueError('yade.linterpolation.%s: the x values must be increasing' % what)
    return x, y


def integral(x, y):
    """Return integral of piecewise-linear function given by points x0,x1,… and y0,y1,…"""
    x, y = _check(x, y, 'integral')
    return sum(.5 * (y[i] + y[i + 1]) * (x[i + 1] - x[i]) for i in range(len(x) - 1))


def revIntegrateLinear(I, x0, y0, x1, y1):
    """Helper function, returns value of integral variable x for linear function f passing through (x0,y0),(x1,y1)
    such that 1. x ∈ [x0,x1] 2. ∫_x0^x f dx = I, and raise ValueError if such number doesn't exist or the solution
    is not unique."""
    if not x1 > x0:
        raise ValueError('yade.linterpolation.revIntegrateLinear: x1 must be greater than x0 (%r, %r)' % (x0, x1))
    k = (y1 - y0) / (x1 - x0)
    # y0*d + k*d**2/2 = I with d = x - x0 in [0, x1-x0]
    if k == 0:
        if y0 == 0:
            if I == 0:
                raise ValueError('yade.linterpolation.revIntegrateLinear: f is zero on [x0,x1]: every x has the integral 0')
            roots = []
        else:
            roots = [I / y0]
    else:
        disc = y0 * y0 + 2 * k * I
        roots = [] if disc < 0 else sorted({(-y0 + s * math.sqrt(disc)) / k for s in (1, -1)})
    L = x1 - x0
    tol = 1e-12 * L
    roots = [min(max(d, 0.), L) for d in roots if -tol <= d <= L + tol]
    if not roots:
        raise ValueError('yade.linterpolation.revIntegrateLinear: the integral %r is not reached between x0=%r and x1=%r' % (I, x0, x1))
    if len(roots) > 1 and roots[1] - roots[0] > tol:
        raise ValueError('yade.linterpolation.revIntegrateLinear: the integral %r is reached twice between x0=%r and x1=%r (x=%r and %r)'
                         % (I, x0, x1, x0 + roots[0], x0 + roots[1]))
    return x0 + roots[0]


def xFractionalFromIntegral(integral, x, y):
    """Return x within range x0…xn such that ∫_x0^x f dx == integral. Raises error if the integral value is not
    reached within the x-range."""
    x, y = _check(x, y, 'xFractionalFromIntegral')
    acc = 0.
    for i in range(len(x) - 1):
        seg = .5 * (y[i] + y[i + 1]) * (x[i + 1] - x[i])
        if x[i + 1] > x[i] and (min(acc, acc + seg) <= integral <= max(acc, acc + seg)):
            return revIntegrateLinear(integral - acc, x[i], y[i], x[i + 1], y[i + 1])
        acc += seg
    raise ValueError('yade.linterpolation.xFractionalFromIntegral: the integral %r is not reached within the x-range (the total is %r)' % (integral, acc))


def xFromIntegral(integralValue, x, y):
    """Return x such that ∫_x0^x f dx == integral. x wraps around at xn. For meaningful results, therefore, x0 should
    == 0"""
    x, y = _check(x, y, 'xFromIntegral')
    period = integral(x, y)
    if period <= 0:
        raise ValueError('yade.linterpolation.xFromIntegral: the integral over one period must be positive, not %r' % period)
    n = math.floor(integralValue / period)
    return n * x[-1] + xFractionalFromIntegral(integralValue - n * period, x, y)


def sanitizeInterpolation(x, y, x0, x1):
    """Extends piecewise-linear function in such way that it spans at least the x0…x1 interval, by adding constant
    padding at the beginning (using y0) and/or at the end (using y1) or not at all. Returns the new (x, y) lists."""
    x, y = _check(x, y, 'sanitizeInterpolation')
    if x0 < x[0]:
        x, y = [x0] + x, [y[0]] + y
    if x1 > x[-1]:
        x, y = x + [x1], y + [y[-1]]
    return x, y
