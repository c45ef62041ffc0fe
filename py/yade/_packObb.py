"""Computation of oriented bounding box for cloud of points."""
import math

from yade.minieigenHP import Quaternion, Vector3

__all__ = ['cloudBestFitOBB']


def _rotation(a, b, c):
    """Quaternion of the z-y-z Euler angles a, b, c."""
    return Quaternion(Vector3(0, 0, 1), a) * Quaternion(Vector3(0, 1, 0), b) * Quaternion(Vector3(0, 0, 1), c)


def cloudBestFitOBB(pts):
    """Return (Vector3 center, Vector3 halfSize, Quaternion orientation) of best-fit oriented bounding-box for given tuple of
    points (uses brute-force velome minimization, do not use for very large clouds).

    A point ``p`` of the cloud is ``center + orientation*l`` with ``|l[i]| <= halfSize[i]``. The orientation minimising
    the box's volume is found by a grid over the rotations (15° steps) refined by a pattern search down to 1e-4 rad."""
    import numpy
    try:
        pts = list(pts)
    except TypeError:
        raise TypeError('cloudBestFitOBB: expected a sequence of points (Vector3), got %s' % type(pts).__name__)
    if len(pts) == 0:
        raise ValueError('cloudBestFitOBB: the cloud has no points')
    try:
        P = numpy.array([[float(p[0]), float(p[1]), float(p[2])] for p in pts])
    except (TypeError, IndexError, ValueError):
        raise TypeError('cloudBestFitOBB: every point must be a Vector3 (or 3 numbers)')
    if not numpy.all(numpy.isfinite(P)):
        raise ValueError('cloudBestFitOBB: the points must be finite')
    mean = P.mean(axis=0)
    P = P - mean

    def matrix(q):
        m = q.toRotationMatrix()
        return numpy.array([[m[i, j] for j in range(3)] for i in range(3)])

    def box(angles):
        q = _rotation(*angles)
        L = P @ matrix(q)  # local coordinates: R^T p
        lo, hi = L.min(axis=0), L.max(axis=0)
        return float(numpy.prod(hi - lo)), q, lo, hi

    # a box is the same under the rotations of the cube: a, c in [0, pi), b in [0, pi/2] cover every box at least once
    step = math.radians(15)
    best = None
    for i in range(12):
        for j in range(7):
            for k in range(12):
                ang = (i * step, j * step, k * step)
                v = box(ang)[0]
                if best is None or v < best[0]:
                    best = (v, ang)
    vol, ang = best
    step /= 2
    while step > 1e-4:
        improved = False
        for d in range(3):
            for s in (-step, step):
                a = list(ang)
                a[d] += s
                v = box(a)[0]
                if v < vol - 1e-15 * max(vol, 1e-300):
                    vol, ang, improved = v, tuple(a), True
        if not improved:
            step /= 2
    vol, q, lo, hi = box(ang)
    mid = (lo + hi) / 2
    center = Vector3(*(mean + matrix(q) @ mid))
    return (center, Vector3(*((hi - lo) / 2)), q)
